// The one place veridem touches HDF5 (C API, RAII).
//
// A file is written under a temporary name beside its destination and
// renamed over it only by commit() (after an fsync): a failed or interrupted run never leaves
// a half-written file and never damages an existing one.  InputFile reads
// one back; its errors name the file and the object.
#pragma once

#include <hdf5.h>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace veridem::h5 {

// An HDF5 object handle closed on destruction.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t));
  Handle(Handle&& o) noexcept;
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle();
  hid_t id() const { return id_; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  herr_t (*close_)(hid_t) = nullptr;
};

// A group or dataset: anything that holds attributes (and, for a group, children).
class Node {
 public:
  explicit Node(Handle h) : h_(std::move(h)) {}
  Node group(const std::string& name) const;  // creates it
  void attribute(const std::string& name, const std::string& value) const;
  void attribute(const std::string& name, double value) const;
  void attribute(const std::string& name, const std::vector<long long>& value) const;
  void string(const std::string& name, const std::string& value) const;  // scalar string dataset
  // float64 dataset of the given shape (row-major); returns it for attributes.
  Node dataset(const std::string& name, const std::vector<double>& data, const std::vector<std::size_t>& shape) const;
  void integers(const std::string& name, const std::vector<long long>& data, const std::vector<std::size_t>& shape) const;
  hid_t id() const { return h_.id(); }

 private:
  Handle h_;
};

class OutputFile {
 public:
  explicit OutputFile(std::string destination);  // creates the temporary file
  ~OutputFile();                                  // removes it unless committed
  Node root() const;
  void commit();  // closes and renames onto the destination

 private:
  std::string destination_, temporary_;
  Handle file_;
  bool committed_ = false;
};

// Values in row-major order and their shape (empty for a scalar).
template <class V> struct Array {
  std::vector<V> values;
  std::vector<std::size_t> shape;
};

// A file opened read-only.  Objects are named by absolute paths, e.g.
// "/stages/5_shear/state/position".  HDF5 prints nothing: every failure is a
// std::runtime_error naming the file and the object
// ("default.h5: no dataset /stages/5_shear/state/position").
class InputFile {
 public:
  explicit InputFile(std::string path);  // throws if missing, unreadable or not HDF5
  const std::string& path() const { return path_; }
  bool exists(const std::string& object) const;
  bool has_attribute(const std::string& object, const std::string& name) const;
  std::vector<std::string> children(const std::string& group) const;  // sorted by name
  Array<double> read_float64(const std::string& dataset) const;         // any float of <= 64 bits
  std::string read_string(const std::string& dataset) const;            // scalar, variable or fixed length
  std::string read_string_attribute(const std::string& object, const std::string& name) const;
  double read_float64_attribute(const std::string& object, const std::string& name) const;
  long long read_integer_attribute(const std::string& object, const std::string& name) const;  // one value
  // Copies an object (a group with everything below it) into `destination` under `name`.
  void copy(const std::string& object, const Node& destination, const std::string& name) const;

 private:
  Handle open_dataset(const std::string& dataset) const;
  Handle open_attribute(const std::string& object, const std::string& name) const;
  std::string read_scalar_string(hid_t object, bool is_attribute, const std::string& description) const;
  hid_t require(hid_t id, const std::string& what) const;  // throws "cannot WHAT" if id < 0
  std::runtime_error error(const std::string& what) const;

  std::string path_;
  Handle file_;
};

}  // namespace veridem::h5
