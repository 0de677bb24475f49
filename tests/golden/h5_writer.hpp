// Writes small HDF5 files for the tests (C API): groups, attributes and
// datasets named by absolute paths, intermediate groups created on the way.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace veridem_golden::test {

class H5Writer {
 public:
  explicit H5Writer(const std::string& path) : file_(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT)) {
    if (file_ < 0) throw std::runtime_error("cannot create " + path);
    links_ = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(links_, 1);
  }
  ~H5Writer() {
    H5Pclose(links_);
    H5Fclose(file_);
  }
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;

  void group(const std::string& path) const { H5Gclose(check(H5Gcreate2(file_, path.c_str(), links_, H5P_DEFAULT, H5P_DEFAULT), path)); }

  void string_attribute(const std::string& object, const std::string& name, const std::string& value) const {
    const hid_t type = utf8_string();
    const hid_t space = H5Screate(H5S_SCALAR);
    const char* text = value.c_str();
    attribute(object, name, type, space, &text);
    H5Sclose(space);
    H5Tclose(type);
  }
  void float64_attribute(const std::string& object, const std::string& name, double value) const {
    const hid_t space = H5Screate(H5S_SCALAR);
    attribute(object, name, H5T_IEEE_F64LE, space, &value, H5T_NATIVE_DOUBLE);
    H5Sclose(space);
  }
  void int64_attribute(const std::string& object, const std::string& name, const std::vector<std::int64_t>& values) const {
    const hsize_t n = values.size();
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    attribute(object, name, H5T_STD_I64LE, space, values.data(), H5T_NATIVE_INT64);
    H5Sclose(space);
  }

  void float64_dataset(const std::string& path, const std::vector<double>& values, const std::vector<hsize_t>& shape) const {
    dataset(path, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), shape);
  }
  void int64_dataset(const std::string& path, const std::vector<std::int64_t>& values, const std::vector<hsize_t>& shape) const {
    dataset(path, H5T_STD_I64LE, H5T_NATIVE_INT64, values.data(), shape);
  }
  void string_dataset(const std::string& path, const std::string& value) const {
    const hid_t type = utf8_string();
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t d = check(H5Dcreate2(file_, path.c_str(), type, space, links_, H5P_DEFAULT, H5P_DEFAULT), path);
    const char* text = value.c_str();
    H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text);
    H5Dclose(d);
    H5Sclose(space);
    H5Tclose(type);
  }

 private:
  static hid_t check(hid_t id, const std::string& what) {
    if (id < 0) throw std::runtime_error("cannot create " + what);
    return id;
  }
  static hid_t utf8_string() {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    return type;
  }
  void attribute(const std::string& object, const std::string& name, hid_t type, hid_t space, const void* data,
                 hid_t memory_type = -1) const {
    const hid_t o = check(H5Oopen(file_, object.c_str(), H5P_DEFAULT), object);
    const hid_t a = check(H5Acreate2(o, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), object + " attribute " + name);
    H5Awrite(a, memory_type < 0 ? type : memory_type, data);
    H5Aclose(a);
    H5Oclose(o);
  }
  void dataset(const std::string& path, hid_t file_type, hid_t memory_type, const void* data, const std::vector<hsize_t>& shape) const {
    const hid_t space = shape.empty() ? H5Screate(H5S_SCALAR) : H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr);
    const hid_t d = check(H5Dcreate2(file_, path.c_str(), file_type, space, links_, H5P_DEFAULT, H5P_DEFAULT), path);
    H5Dwrite(d, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    H5Dclose(d);
    H5Sclose(space);
  }

  hid_t file_;
  hid_t links_;
};

}  // namespace veridem_golden::test
