# Flags every veridem target uses.
add_library(veridem_flags INTERFACE)
target_compile_options(veridem_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wno-psabi
  # GCC contracts a*b+c into FMA by default; results would then depend on -march.
  # Off, -O2 and -O3 -march=native give bit-identical results for every precision.
  -ffp-contract=off)
if(VERIDEM_SANITIZE)
  target_compile_options(veridem_flags INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(veridem_flags INTERFACE -fsanitize=address,undefined)
endif()
