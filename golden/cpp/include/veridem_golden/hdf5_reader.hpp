// A read-only view of one HDF5 file that may have been written by anyone.
//
// Every failure — not HDF5, truncated, a missing or wrong-typed object, an
// absurd size — is a std::runtime_error "FILE: OBJECT: what is wrong"; nothing
// is allocated before its size is checked against Limits, HDF5 prints
// nothing, and only hard links are followed (a soft or external link could
// loop or reach another file).  Objects are named by absolute paths
// ("/cases/c1/expected/e/value").
#pragma once

#include "veridem_golden/array.hpp"
#include "veridem_golden/utf8.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace veridem_golden::hdf5 {

// What the reader accepts; anything larger is refused before it is read.
struct Limits {
  static constexpr std::size_t max_rank = 8;
  static constexpr std::size_t max_elements = std::size_t{1} << 24;        // per dataset (128 MiB of float64)
  static constexpr std::size_t max_total_elements = std::size_t{1} << 26;  // per file
  static constexpr std::size_t max_string_bytes = std::size_t{1} << 24;
  static constexpr std::size_t max_strings = 64;                            // elements of a string array
  static constexpr std::size_t max_name_bytes = 4096;
  static constexpr std::size_t max_links = std::size_t{1} << 20;            // per group
  static constexpr std::size_t max_attributes = 4096;                       // per object
};

struct IntegerArray {
  std::vector<std::int64_t> values;
  std::vector<std::size_t> shape;
};

// An HDF5 identifier closed on destruction.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), close_(o.close_) {}
  Handle& operator=(Handle&& o) noexcept {
    std::swap(id_, o.id_);
    std::swap(close_, o.close_);
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id_ >= 0 && close_) close_(id_);
  }
  hid_t get() const { return id_; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  herr_t (*close_)(hid_t) = nullptr;
};

// Turns HDF5's automatic error printing off for its lifetime (scopes nest).
class SilentErrors {
 public:
  SilentErrors() {
    H5Eget_auto2(H5E_DEFAULT, &handler_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~SilentErrors() { H5Eset_auto2(H5E_DEFAULT, handler_, data_); }
  SilentErrors(const SilentErrors&) = delete;
  SilentErrors& operator=(const SilentErrors&) = delete;

 private:
  H5E_auto2_t handler_ = nullptr;
  void* data_ = nullptr;
};

// "/cases" + "c1" = "/cases/c1".
inline std::string child_path(const std::string& parent, const std::string& name) {
  return parent == "/" ? "/" + name : parent + "/" + name;
}

namespace detail {

// The innermost message on HDF5's error stack ("truncated file: eof = …"), or "".
inline std::string last_hdf5_error() {
  std::string message;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
        if (n == 0 && e->desc) *static_cast<std::string*>(out) = std::string(e->desc).substr(0, 200);
        return 0;
      },
      &message);
  return is_valid_utf8(message) ? message : std::string();
}

// "integer (32-bit)", "float (64-bit)", "string", "compound", …
inline std::string type_description(hid_t type) {
  const std::string bits = " (" + std::to_string(8 * H5Tget_size(type)) + "-bit)";
  switch (H5Tget_class(type)) {
    case H5T_INTEGER: return "integer" + bits;
    case H5T_FLOAT: return "float" + bits;
    case H5T_STRING: return "string";
    case H5T_COMPOUND: return "compound";
    case H5T_ENUM: return "enum";
    case H5T_ARRAY: return "array";
    case H5T_VLEN: return "variable-length sequence";
    case H5T_OPAQUE: return "opaque";
    case H5T_BITFIELD: return "bitfield";
    case H5T_REFERENCE: return "reference";
    case H5T_TIME: return "time";
    default: return "unknown type";
  }
}

inline bool has_control_characters(const std::string& text) {
  return std::any_of(text.begin(), text.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7F; });
}

}  // namespace detail

class File {
 public:
  // Throws when the file is missing, not HDF5, truncated or damaged.
  explicit File(std::string path) : path_(std::move(path)) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path_, ec))
      throw error(std::filesystem::is_directory(path_, ec) ? "a directory, not a file" : "no such file");
    const SilentErrors silent;
    const htri_t is_hdf5 = H5Fis_hdf5(path_.c_str());
    if (is_hdf5 == 0) throw error("not an HDF5 file");
    if (is_hdf5 < 0) throw error("cannot read the file" + hdf5_says());
    file_ = Handle(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (file_.get() < 0) throw error("cannot open: a truncated, damaged or locked HDF5 file" + hdf5_says());
  }

  const std::string& path() const { return path_; }

  enum class Kind { missing, group, dataset, other };
  Kind kind(const std::string& object) const {
    const SilentErrors silent;
    const Handle h = open_if_present(object);
    if (h.get() < 0) return Kind::missing;
    switch (H5Iget_type(h.get())) {
      case H5I_GROUP: return Kind::group;
      case H5I_DATASET: return Kind::dataset;
      default: return Kind::other;
    }
  }

  // The names of a group's links, sorted; each a hard link whose name is
  // valid UTF-8 without control characters.
  std::vector<std::string> children(const std::string& group) const {
    const SilentErrors silent;
    const Handle g = open_group(group);
    H5G_info_t info;
    require(H5Gget_info(g.get(), &info), group, "cannot list the group");
    if (info.nlinks > Limits::max_links)
      throw error(group, "has " + std::to_string(info.nlinks) + " links, more than " + std::to_string(Limits::max_links));
    std::vector<std::string> names;
    for (hsize_t i = 0; i < info.nlinks; ++i) {
      const ssize_t length = H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
      if (length < 0) throw error(group, "cannot read the name of link " + std::to_string(i) + hdf5_says());
      if (static_cast<std::size_t>(length) > Limits::max_name_bytes)
        throw error(group, "link " + std::to_string(i) + " has a name of " + std::to_string(length) + " bytes");
      std::string name(static_cast<std::size_t>(length) + 1, '\0');
      if (H5Lget_name_by_idx(g.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT) < 0)
        throw error(group, "cannot read the name of link " + std::to_string(i) + hdf5_says());
      name.resize(static_cast<std::size_t>(length));
      check_name(group, name);
      H5L_info_t link;
      if (H5Lget_info(g.get(), name.c_str(), &link, H5P_DEFAULT) < 0 || link.type != H5L_TYPE_HARD)
        throw error(child_path(group, name), "is a soft or external link (only hard links are read)");
      names.push_back(std::move(name));
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  // The names of an object's attributes, sorted.
  std::vector<std::string> attribute_names(const std::string& object) const {
    const SilentErrors silent;
    const Handle h = open(object);
    struct Collected {
      std::vector<std::string> names;
      bool too_many = false;
    } collected;
    hsize_t position = 0;
    const herr_t status = H5Aiterate2(
        h.get(), H5_INDEX_NAME, H5_ITER_INC, &position,
        [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
          auto& c = *static_cast<Collected*>(out);
          if (c.names.size() == Limits::max_attributes) {
            c.too_many = true;
            return 1;  // stops the iteration
          }
          c.names.emplace_back(name, strnlen(name, Limits::max_name_bytes + 1));
          return 0;
        },
        &collected);
    if (status < 0) throw error(object, "cannot list the attributes" + hdf5_says());
    if (collected.too_many) throw error(object, "has more than " + std::to_string(Limits::max_attributes) + " attributes");
    for (const auto& name : collected.names) check_name(object, name);
    std::sort(collected.names.begin(), collected.names.end());
    return collected.names;
  }

  // A scalar (or one-element) string attribute.
  std::string string_attribute(const std::string& object, const std::string& name) const {
    std::vector<std::string> values = string_list_attribute(object, name);
    if (values.size() != 1) throw error(attribute_path(object, name), "holds " + std::to_string(values.size()) + " strings, expected one");
    return std::move(values.front());
  }

  // A string attribute the report prints within one of its lines: a control
  // character (a line break) could forge a line, so it is refused.
  std::string one_line_attribute(const std::string& object, const std::string& name) const {
    std::string text = string_attribute(object, name);
    if (detail::has_control_characters(text))
      throw error(attribute_path(object, name), "holds control characters (it is printed as one line)");
    return text;
  }

  // A string attribute, scalar or one-dimensional.
  std::vector<std::string> string_list_attribute(const std::string& object, const std::string& name) const {
    const SilentErrors silent;
    const Handle h = open(object);
    const Handle a = open_attribute(h, object, name);
    return read_strings(a.get(), true, attribute_path(object, name));
  }

  // A scalar (or one-element) float64 attribute.
  double float64_attribute(const std::string& object, const std::string& name) const {
    const SilentErrors silent;
    const std::string described = attribute_path(object, name);
    const Handle h = open(object);
    const Handle a = open_attribute(h, object, name);
    const Handle type(H5Aget_type(a.get()), H5Tclose);
    require(type.get(), described, "cannot read the type");
    check_float64(type.get(), described);
    const Handle space(H5Aget_space(a.get()), H5Sclose);
    require(space.get(), described, "cannot read the dataspace");
    if (element_count(extent(space.get(), described), described) != 1) throw error(described, "is not a scalar");
    double value;
    require(H5Aread(a.get(), H5T_NATIVE_DOUBLE, &value), described, "cannot read");
    return value;
  }

  // An integer attribute of at most max_strings elements, flattened.
  std::vector<std::int64_t> integer_attribute(const std::string& object, const std::string& name) const {
    const SilentErrors silent;
    const std::string described = attribute_path(object, name);
    const Handle h = open(object);
    const Handle a = open_attribute(h, object, name);
    const Handle type(H5Aget_type(a.get()), H5Tclose);
    require(type.get(), described, "cannot read the type");
    check_integer(type.get(), described);
    const Handle space(H5Aget_space(a.get()), H5Sclose);
    require(space.get(), described, "cannot read the dataspace");
    const std::size_t n = element_count(extent(space.get(), described), described);
    if (n > Limits::max_strings) throw error(described, "has " + std::to_string(n) + " elements");
    std::vector<std::int64_t> values(n);
    if (n) require(H5Aread(a.get(), H5T_NATIVE_INT64, values.data()), described, "cannot read");
    return values;
  }

  // A dataset's type class (H5T_FLOAT, H5T_STRING, …): which reader applies.
  H5T_class_t type_class(const std::string& dataset) const {
    const SilentErrors silent;
    const Handle d = open_dataset(dataset);
    const Handle type(H5Dget_type(d.get()), H5Tclose);
    require(type.get(), dataset, "cannot read the type");
    return H5Tget_class(type.get());
  }

  // A scalar (or one-element) string dataset.
  std::string string_dataset(const std::string& dataset) const {
    const SilentErrors silent;
    const Handle d = open_dataset(dataset);
    std::vector<std::string> values = read_strings(d.get(), false, dataset);
    if (values.size() != 1) throw error(dataset, "holds " + std::to_string(values.size()) + " strings, expected one");
    return std::move(values.front());
  }

  // A float64 dataset of any shape (rank ≤ max_rank).
  Array float64_dataset(const std::string& dataset) const { return read_doubles(dataset, false); }

  // A dataset of any float or integer type (at most 64 bits), read as float64.
  Array real_dataset(const std::string& dataset) const { return read_doubles(dataset, true); }

  // An integer dataset of any shape, read as int64.
  IntegerArray int64_dataset(const std::string& dataset) const {
    const SilentErrors silent;
    const Handle d = open_dataset(dataset);
    const Handle type(H5Dget_type(d.get()), H5Tclose);
    require(type.get(), dataset, "cannot read the type");
    check_integer(type.get(), dataset);
    IntegerArray out;
    std::size_t n;
    std::tie(out.shape, n) = dataset_extent(d, dataset);
    out.values.resize(n);
    if (!out.values.empty()) read_all(d, dataset, H5T_NATIVE_INT64, out.values.data());
    return out;
  }

  // "FILE: OBJECT: what".
  std::runtime_error error(const std::string& object, const std::string& what) const {
    return std::runtime_error(path_ + ": " + object + ": " + what);
  }

 private:
  std::runtime_error error(const std::string& what) const { return std::runtime_error(path_ + ": " + what); }
  static std::string hdf5_says() {
    const std::string message = detail::last_hdf5_error();
    return message.empty() ? "" : " (HDF5: " + message + ")";
  }
  static std::string attribute_path(const std::string& object, const std::string& name) {
    return object + " attribute " + name;
  }
  template <class Id> void require(Id status, const std::string& object, const std::string& what) const {
    if (status < 0) throw error(object, what + hdf5_says());
  }

  void check_name(const std::string& where, const std::string& name) const {
    if (!is_valid_utf8(name)) throw error(where, "holds a name that is not valid UTF-8");
    if (name.size() > Limits::max_name_bytes) throw error(where, "holds a name longer than " + std::to_string(Limits::max_name_bytes) + " bytes");
    if (detail::has_control_characters(name)) throw error(where, "holds a name with control characters");
  }

  // The object at `object`, or an invalid handle when some component is
  // missing or not a hard link.
  Handle open_if_present(const std::string& object) const {
    if (object.empty() || object.front() != '/') return {};
    Handle current(H5Oopen(file_.get(), "/", H5P_DEFAULT), H5Oclose);
    std::size_t start = 1;
    while (current.get() >= 0 && start < object.size()) {
      const std::size_t end = std::min(object.find('/', start), object.size());
      const std::string name = object.substr(start, end - start);
      if (name.empty() || H5Lexists(current.get(), name.c_str(), H5P_DEFAULT) <= 0) return {};
      H5L_info_t link;
      if (H5Lget_info(current.get(), name.c_str(), &link, H5P_DEFAULT) < 0 || link.type != H5L_TYPE_HARD) return {};
      current = Handle(H5Oopen(current.get(), name.c_str(), H5P_DEFAULT), H5Oclose);
      start = end + 1;
    }
    return current;
  }

  Handle open(const std::string& object) const {
    Handle h = open_if_present(object);
    if (h.get() < 0) throw error(object, "missing (or not reached by hard links)");
    return h;
  }

  Handle open_group(const std::string& group) const {
    Handle h = open(group);
    if (H5Iget_type(h.get()) != H5I_GROUP) throw error(group, "is not a group");
    return h;
  }

  Handle open_dataset(const std::string& dataset) const {
    Handle h = open(dataset);
    if (H5Iget_type(h.get()) != H5I_DATASET) throw error(dataset, "is not a dataset");
    return h;
  }

  Handle open_attribute(const Handle& on, const std::string& object, const std::string& name) const {
    const htri_t exists = H5Aexists(on.get(), name.c_str());
    if (exists < 0) throw error(object, "cannot look up attribute " + name + hdf5_says());
    if (exists == 0) throw error(attribute_path(object, name), "missing");
    Handle a(H5Aopen(on.get(), name.c_str(), H5P_DEFAULT), H5Aclose);
    require(a.get(), attribute_path(object, name), "cannot open");
    return a;
  }

  void check_float64(hid_t type, const std::string& object) const {
    if (H5Tget_class(type) != H5T_FLOAT || H5Tget_size(type) != 8)
      throw error(object, "is " + detail::type_description(type) + ", expected float64");
  }

  void check_integer(hid_t type, const std::string& object) const {
    if (H5Tget_class(type) != H5T_INTEGER || H5Tget_size(type) > 8)
      throw error(object, "is " + detail::type_description(type) + ", expected an integer");
  }

  Array read_doubles(const std::string& dataset, bool any_real) const {
    const SilentErrors silent;
    const Handle d = open_dataset(dataset);
    const Handle type(H5Dget_type(d.get()), H5Tclose);
    require(type.get(), dataset, "cannot read the type");
    const H5T_class_t kind = H5Tget_class(type.get());
    if (!any_real || (kind != H5T_FLOAT && kind != H5T_INTEGER) || H5Tget_size(type.get()) > 8) check_float64(type.get(), dataset);
    Array out;
    if (kind == H5T_FLOAT && H5Tget_size(type.get()) < 8)
      out.narrow_type = detail::type_description(type.get());
    std::size_t n;
    std::tie(out.shape, n) = dataset_extent(d, dataset);
    out.values.resize(n);
    if (!out.values.empty()) read_all(d, dataset, H5T_NATIVE_DOUBLE, out.values.data());
    return out;
  }

  // Every element of a dataset, converted to `memory_type`.  When the read
  // fails because the data went through a filter this HDF5 library lacks
  // (h5py's LZF, say: a plugin), the message names the filter, since HDF5's
  // own names only the plugin folder it searched.
  void read_all(const Handle& d, const std::string& dataset, hid_t memory_type, void* buffer) const {
    if (H5Dread(d.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer) >= 0) return;
    const std::string hdf5_message = hdf5_says();  // before other calls replace HDF5's error stack
    const std::string filter = undecodable_filter(d);
    if (filter.empty()) throw error(dataset, "cannot read" + hdf5_message);
    throw error(dataset, "cannot read: it is stored through " + filter +
                             ", which this HDF5 library cannot decode; write it uncompressed or with gzip (deflate)");
  }

  // The first of a dataset's filters this library cannot decode, as
  // `HDF5 filter 32000 ("lzf")`; "" when there is none or they cannot be read.
  static std::string undecodable_filter(const Handle& d) {
    const Handle properties(H5Dget_create_plist(d.get()), H5Pclose);
    const int filters = properties.get() < 0 ? 0 : H5Pget_nfilters(properties.get());
    for (int i = 0; i < filters; ++i) {
      unsigned flags = 0, filter_config = 0;
      std::size_t values = 0;
      char name[64] = "";
      const H5Z_filter_t id = H5Pget_filter2(properties.get(), static_cast<unsigned>(i), &flags, &values, nullptr,
                                             sizeof name, name, &filter_config);
      if (id < 0 || H5Zfilter_avail(id) > 0) continue;
      const std::string label(name, strnlen(name, sizeof name));  // the file's text: shown only if printable
      const bool printable = !label.empty() && is_valid_utf8(label) && !detail::has_control_characters(label);
      return "HDF5 filter " + std::to_string(id) + (printable ? " (\"" + label + "\")" : "");
    }
    return "";
  }

  // The dimensions of a dataspace (empty for a scalar), after checking its rank.
  std::vector<std::size_t> extent(hid_t space, const std::string& object) const {
    const H5S_class_t kind = H5Sget_simple_extent_type(space);
    if (kind == H5S_SCALAR) return {};
    if (kind != H5S_SIMPLE) throw error(object, "has an empty (null) dataspace");
    const int rank = H5Sget_simple_extent_ndims(space);
    require(rank, object, "cannot read the rank");
    if (static_cast<std::size_t>(rank) > Limits::max_rank)
      throw error(object, "has rank " + std::to_string(rank) + ", more than " + std::to_string(Limits::max_rank));
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
    require(H5Sget_simple_extent_dims(space, dims.data(), nullptr), object, "cannot read the shape");
    return {dims.begin(), dims.end()};
  }

  // The number of elements of `shape`, refused above the limits (this
  // dataset's and the file's running total).
  std::size_t element_count(const std::vector<std::size_t>& shape, const std::string& object) const {
    std::size_t n = 1;
    for (const std::size_t d : shape) {
      if (d != 0 && n > Limits::max_elements / d)
        throw error(object, "has shape " + shape_text(shape) + ", more than " + std::to_string(Limits::max_elements) + " elements");
      n *= d;
    }
    if (n > Limits::max_elements)
      throw error(object, "has shape " + shape_text(shape) + ", more than " + std::to_string(Limits::max_elements) + " elements");
    if (n > Limits::max_total_elements - elements_read_)
      throw error(object, "the file holds more than " + std::to_string(Limits::max_total_elements) + " elements in all");
    elements_read_ += n;
    return n;
  }

  // A dataset's shape and element count, refusing absurd sizes, storage
  // outside this file (external, virtual) and elements never written.
  std::pair<std::vector<std::size_t>, std::size_t> dataset_extent(const Handle& d, const std::string& dataset) const {
    const Handle space(H5Dget_space(d.get()), H5Sclose);
    require(space.get(), dataset, "cannot read the dataspace");
    std::vector<std::size_t> shape = extent(space.get(), dataset);
    const std::size_t n = element_count(shape, dataset);
    const Handle plist(H5Dget_create_plist(d.get()), H5Pclose);
    require(plist.get(), dataset, "cannot read the creation properties");
    if (H5Pget_layout(plist.get()) == H5D_VIRTUAL || H5Pget_external_count(plist.get()) != 0)
      throw error(dataset, "keeps its data outside the file (virtual or external storage)");
    if (n != 0 && H5Dget_storage_size(d.get()) == 0) throw error(dataset, "holds no data (its elements were never written)");
    return {std::move(shape), n};
  }

  // The strings of a scalar or one-dimensional string dataset or attribute,
  // fixed or variable length, each checked to be UTF-8.
  std::vector<std::string> read_strings(hid_t object, bool is_attribute, const std::string& described) const {
    const Handle type(is_attribute ? H5Aget_type(object) : H5Dget_type(object), H5Tclose);
    require(type.get(), described, "cannot read the type");
    if (H5Tget_class(type.get()) != H5T_STRING)
      throw error(described, "is " + detail::type_description(type.get()) + ", expected a string");
    const Handle space(is_attribute ? H5Aget_space(object) : H5Dget_space(object), H5Sclose);
    require(space.get(), described, "cannot read the dataspace");
    const std::vector<std::size_t> shape = extent(space.get(), described);
    if (shape.size() > 1) throw error(described, "is a string array of shape " + shape_text(shape));
    const std::size_t n = shape.empty() ? 1 : shape.front();
    if (n > Limits::max_strings) throw error(described, "holds " + std::to_string(n) + " strings");
    const auto read = [&](hid_t memory, void* into) {
      return is_attribute ? H5Aread(object, memory, into) : H5Dread(object, memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, into);
    };
    std::vector<std::string> out;
    if (H5Tis_variable_str(type.get()) > 0) {
      const Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
      H5Tset_size(memory.get(), H5T_VARIABLE);
      H5Tset_cset(memory.get(), H5Tget_cset(type.get()));
      // HDF5 allocates each string as it reads it, no larger than the file
      // holds (H5Dvlen_get_buf_size would size them first but crashes on a
      // scalar dataspace in HDF5 1.10); the lengths are checked after.
      std::vector<char*> pointers(n, nullptr);
      if (n) require(read(memory.get(), pointers.data()), described, "cannot read");
      std::size_t total = 0;
      for (char* p : pointers) {
        const std::size_t length = p ? strnlen(p, Limits::max_string_bytes + 1) : 0;
        total += length;
        if (total <= Limits::max_string_bytes) out.emplace_back(p ? p : "", length);
        H5free_memory(p);
      }
      if (total > Limits::max_string_bytes) throw error(described, "holds more than " + std::to_string(Limits::max_string_bytes) + " bytes of text");
    } else {
      const std::size_t size = H5Tget_size(type.get());
      if (size == 0 || size > Limits::max_string_bytes / std::max<std::size_t>(n, 1))
        throw error(described, "has fixed-length strings of " + std::to_string(size) + " bytes");
      std::vector<char> bytes(n * size);
      if (n) require(read(type.get(), bytes.data()), described, "cannot read");
      const bool space_padded = H5Tget_strpad(type.get()) == H5T_STR_SPACEPAD;
      for (std::size_t k = 0; k < n; ++k) {
        const char* begin = bytes.data() + k * size;
        std::string text(begin, strnlen(begin, size));
        if (space_padded) text.erase(text.find_last_not_of(' ') + 1);
        out.push_back(std::move(text));
      }
    }
    for (const auto& text : out)
      if (!is_valid_utf8(text)) throw error(described, "is not valid UTF-8");
    return out;
  }

  std::string path_;
  Handle file_;
  mutable std::size_t elements_read_ = 0;
};

}  // namespace veridem_golden::hdf5
