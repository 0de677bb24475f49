// consumer GOLDEN.h5 [CANDIDATE.h5]: prints how many cases the golden file
// holds and its first case's first expected value, then checks the candidate
// against the golden files beside GOLDEN.h5 (exit 0, 1 or 2 as veridem check).
#include <veridem_golden/veridem_golden.hpp>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: consumer GOLDEN.h5 [CANDIDATE.h5]\n");
    return 2;
  }
  try {
    const veridem_golden::GoldenFile golden = veridem_golden::load_golden(argv[1]);
    const veridem_golden::Case& first = golden.cases.front();
    const veridem_golden::Expected& e = first.expected.front();
    std::printf("%s: family %s, %zu cases\n", argv[1], golden.family.c_str(), golden.cases.size());
    std::printf("case %s: %s = %.17g %s (exact %.21Lg, %s, tolerance %g + %g |g|)\n", first.id.c_str(), e.quantity.c_str(),
                e.value.values.front(), e.units.c_str(), e.exact(0), e.scheme.c_str(), e.tolerance_abs, e.tolerance_rel);
    if (argc == 2) return 0;
    const std::string directory = std::filesystem::path(argv[1]).parent_path().string();
    const veridem_golden::Report report = veridem_golden::check_files(argv[2], directory.empty() ? "." : directory);
    std::fputs(veridem_golden::format_table(report).c_str(), stdout);
    return report.exit_status();
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 2;
  }
}
