#include "veridem/io/h5_file.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <fcntl.h>
#include <unistd.h>

namespace veridem::h5 {
namespace {
hid_t check(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("HDF5: cannot " + what);
  return id;
}
void check_status(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: cannot " + what);
}
Handle dataspace(const std::vector<std::size_t>& shape) {
  std::vector<hsize_t> dims(shape.begin(), shape.end());
  if (dims.empty()) return {check(H5Screate(H5S_SCALAR), "create a dataspace"), H5Sclose};
  return {check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), "create a dataspace"), H5Sclose};
}
// Creation properties without modification times, so that the same run
// gives a byte-identical file (HDF5 stores times in object headers by default).
Handle untimed(hid_t property_class) {
  Handle p(check(H5Pcreate(property_class), "create a property list"), H5Pclose);
  check_status(H5Pset_obj_track_times(p.id(), false), "turn off time tracking");
  return p;
}
// Variable-length UTF-8: h5py and most readers return it as a str.
Handle string_type() {
  Handle t(check(H5Tcopy(H5T_C_S1), "copy the string type"), H5Tclose);
  check_status(H5Tset_size(t.id(), H5T_VARIABLE), "size a string type");
  check_status(H5Tset_cset(t.id(), H5T_CSET_UTF8), "set UTF-8");
  return t;
}
}  // namespace

Handle::Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
Handle::Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
Handle& Handle::operator=(Handle&& o) noexcept {
  std::swap(id_, o.id_);
  std::swap(close_, o.close_);
  return *this;
}
Handle::~Handle() {
  if (id_ >= 0 && close_) close_(id_);
}

Node Node::group(const std::string& name) const {
  return Node({check(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, untimed(H5P_GROUP_CREATE).id(), H5P_DEFAULT), "create group " + name),
                H5Gclose});
}

void Node::attribute(const std::string& name, const std::string& value) const {
  Handle type = string_type();
  Handle space = dataspace({});
  const char* text = value.c_str();
  Handle a(check(H5Acreate2(id(), name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT), "create attribute " + name),
           H5Aclose);
  check_status(H5Awrite(a.id(), type.id(), &text), "write attribute " + name);
}

void Node::attribute(const std::string& name, double value) const {
  Handle space = dataspace({});
  Handle a(check(H5Acreate2(id(), name.c_str(), H5T_IEEE_F64LE, space.id(), H5P_DEFAULT, H5P_DEFAULT), "create attribute " + name),
           H5Aclose);
  check_status(H5Awrite(a.id(), H5T_NATIVE_DOUBLE, &value), "write attribute " + name);
}

void Node::attribute(const std::string& name, const std::vector<long long>& value) const {
  Handle space = dataspace({value.size()});
  Handle a(check(H5Acreate2(id(), name.c_str(), H5T_STD_I64LE, space.id(), H5P_DEFAULT, H5P_DEFAULT), "create attribute " + name),
           H5Aclose);
  check_status(H5Awrite(a.id(), H5T_NATIVE_LLONG, value.data()), "write attribute " + name);
}

void Node::string(const std::string& name, const std::string& value) const {
  Handle type = string_type();
  Handle space = dataspace({});
  const char* text = value.c_str();
  Handle d(check(H5Dcreate2(id(), name.c_str(), type.id(), space.id(), H5P_DEFAULT, untimed(H5P_DATASET_CREATE).id(), H5P_DEFAULT),
                 "create dataset " + name),
           H5Dclose);
  check_status(H5Dwrite(d.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &text), "write dataset " + name);
}

Node Node::dataset(const std::string& name, const std::vector<double>& data, const std::vector<std::size_t>& shape) const {
  Handle space = dataspace(shape);
  Handle d(check(H5Dcreate2(id(), name.c_str(), H5T_IEEE_F64LE, space.id(), H5P_DEFAULT, untimed(H5P_DATASET_CREATE).id(), H5P_DEFAULT),
                 "create dataset " + name),
           H5Dclose);
  if (!data.empty())
    check_status(H5Dwrite(d.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "write dataset " + name);
  return Node(std::move(d));
}

void Node::integers(const std::string& name, const std::vector<long long>& data, const std::vector<std::size_t>& shape) const {
  Handle space = dataspace(shape);
  Handle d(check(H5Dcreate2(id(), name.c_str(), H5T_STD_I64LE, space.id(), H5P_DEFAULT, untimed(H5P_DATASET_CREATE).id(), H5P_DEFAULT),
                 "create dataset " + name),
           H5Dclose);
  if (!data.empty())
    check_status(H5Dwrite(d.id(), H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), "write dataset " + name);
}

OutputFile::OutputFile(std::string destination)
    : destination_(std::move(destination)), temporary_(destination_ + ".tmp-" + std::to_string(getpid())) {
  file_ = Handle(check(H5Fcreate(temporary_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                       "create " + temporary_ + " (is the folder writable?)"),
                 H5Fclose);
}

OutputFile::~OutputFile() {
  if (committed_) return;
  file_ = Handle();
  std::remove(temporary_.c_str());
}

Node OutputFile::root() const {
  return Node({check(H5Gopen2(file_.id(), "/", H5P_DEFAULT), "open the root group"), H5Gclose});
}

namespace {
// Waits until the file's (or folder's) bytes are on the disk.
void sync_to_disk(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw std::runtime_error("cannot open " + path + " to sync it to disk");
  const int status = ::fsync(fd);
  ::close(fd);
  if (status != 0) throw std::runtime_error("cannot sync " + path + " to disk");
}
}  // namespace

// Close, fsync, rename, fsync the folder: after a crash at any point the
// destination holds either its old bytes or all of the new ones.
void OutputFile::commit() {
  check_status(H5Fflush(file_.id(), H5F_SCOPE_GLOBAL), "flush " + temporary_);
  file_ = Handle();
  sync_to_disk(temporary_);
  if (std::rename(temporary_.c_str(), destination_.c_str()) != 0)
    throw std::runtime_error("cannot rename " + temporary_ + " to " + destination_);
  committed_ = true;
  sync_to_disk(std::filesystem::absolute(destination_).parent_path().string());
}

}  // namespace veridem::h5

namespace veridem::h5 {
namespace {
// Turns off HDF5's printing of its error stack while alive: a missing
// object is reported once, by our exception.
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

bool is_float64(hid_t type) { return H5Tget_class(type) == H5T_FLOAT && H5Tget_size(type) <= sizeof(double); }
}  // namespace

InputFile::InputFile(std::string path) : path_(std::move(path)) {
  SilentErrors quiet;
  std::error_code ignored;
  if (!std::filesystem::exists(path_, ignored)) throw error("no such file");
  const htri_t is_hdf5 = H5Fis_hdf5(path_.c_str());
  if (is_hdf5 == 0) throw error("not an HDF5 file");
  if (is_hdf5 < 0) throw error("cannot open (is it a readable file?)");
  file_ = Handle(require(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open the file"), H5Fclose);
}

bool InputFile::exists(const std::string& object) const {
  SilentErrors quiet;
  // H5Lexists fails unless every group on the way exists: walk down.
  std::size_t end = 0;
  do {
    end = object.find('/', end + 1);
    const std::string prefix = object.substr(0, end);
    if (prefix != "/" && H5Lexists(file_.id(), prefix.c_str(), H5P_DEFAULT) <= 0) return false;
  } while (end != std::string::npos);
  return true;
}

bool InputFile::has_attribute(const std::string& object, const std::string& name) const {
  SilentErrors quiet;
  return exists(object) && H5Aexists_by_name(file_.id(), object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

std::vector<std::string> InputFile::children(const std::string& group) const {
  SilentErrors quiet;
  if (!exists(group)) throw error("no group " + group);
  const hid_t id = H5Gopen2(file_.id(), group.c_str(), H5P_DEFAULT);
  if (id < 0) throw error(group + " is not a group");
  const Handle g(id, H5Gclose);
  H5G_info_t info;
  require(H5Gget_info(g.id(), &info), "list " + group);
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t size = H5Lget_name_by_idx(g.id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    std::vector<char> name(require(size, "list " + group) + 1);
    H5Lget_name_by_idx(g.id(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT);
    names.emplace_back(name.data(), size);
  }
  std::sort(names.begin(), names.end());
  return names;
}

Array<double> InputFile::read_float64(const std::string& dataset) const {
  SilentErrors quiet;
  const Handle d = open_dataset(dataset);
  const Handle type(require(H5Dget_type(d.id()), "read the type of " + dataset), H5Tclose);
  if (!is_float64(type.id())) throw error(dataset + " is not a float64 dataset");
  const Handle space(require(H5Dget_space(d.id()), "read the shape of " + dataset), H5Sclose);
  if (H5Sget_simple_extent_type(space.id()) == H5S_NULL) throw error(dataset + " has no dataspace");
  std::vector<hsize_t> dims(require(H5Sget_simple_extent_ndims(space.id()), "read the shape of " + dataset));
  H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  Array<double> out{std::vector<double>(H5Sget_simple_extent_npoints(space.id())),
                    std::vector<std::size_t>(dims.begin(), dims.end())};
  if (!out.values.empty())
    require(H5Dread(d.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.values.data()), "read " + dataset);
  return out;
}

std::string InputFile::read_string(const std::string& dataset) const {
  SilentErrors quiet;
  const Handle d = open_dataset(dataset);
  return read_scalar_string(d.id(), false, "dataset " + dataset);
}

std::string InputFile::read_string_attribute(const std::string& object, const std::string& name) const {
  SilentErrors quiet;
  const Handle a = open_attribute(object, name);
  return read_scalar_string(a.id(), true, "attribute " + name + " of " + object);
}

double InputFile::read_float64_attribute(const std::string& object, const std::string& name) const {
  SilentErrors quiet;
  const Handle a = open_attribute(object, name);
  const std::string description = "attribute " + name + " of " + object;
  const Handle type(require(H5Aget_type(a.id()), "read the type of " + description), H5Tclose);
  const Handle space(require(H5Aget_space(a.id()), "read the shape of " + description), H5Sclose);
  if (!is_float64(type.id()) || H5Sget_simple_extent_npoints(space.id()) != 1)
    throw error(description + " is not a float64 scalar");
  double value = 0;
  require(H5Aread(a.id(), H5T_NATIVE_DOUBLE, &value), "read " + description);
  return value;
}

long long InputFile::read_integer_attribute(const std::string& object, const std::string& name) const {
  SilentErrors quiet;
  const Handle a = open_attribute(object, name);
  const std::string description = "attribute " + name + " of " + object;
  const Handle type(require(H5Aget_type(a.id()), "read the type of " + description), H5Tclose);
  const Handle space(require(H5Aget_space(a.id()), "read the shape of " + description), H5Sclose);
  if (H5Tget_class(type.id()) != H5T_INTEGER || H5Sget_simple_extent_npoints(space.id()) != 1)
    throw error(description + " is not an integer scalar");
  long long value = 0;
  require(H5Aread(a.id(), H5T_NATIVE_LLONG, &value), "read " + description);
  return value;
}

void InputFile::copy(const std::string& object, const Node& destination, const std::string& name) const {
  SilentErrors quiet;
  if (!exists(object)) throw error("no object " + object + " to copy");
  require(H5Ocopy(file_.id(), object.c_str(), destination.id(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), "copy " + object);
}

Handle InputFile::open_dataset(const std::string& dataset) const {
  if (!exists(dataset)) throw error("no dataset " + dataset);
  const hid_t id = H5Dopen2(file_.id(), dataset.c_str(), H5P_DEFAULT);
  if (id < 0) throw error(dataset + " is not a dataset");
  return {id, H5Dclose};
}

Handle InputFile::open_attribute(const std::string& object, const std::string& name) const {
  if (!exists(object)) throw error("no object " + object + " (looking for its attribute " + name + ")");
  if (!has_attribute(object, name)) throw error("no attribute " + name + " on " + object);
  return {require(H5Aopen_by_name(file_.id(), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
                  "open attribute " + name + " of " + object),
          H5Aclose};
}

// Strings are read in their own character set, so that no conversion is
// attempted.  The writer stores variable-length strings (string_type above);
// its first version (commit c176337, same format version) fixed-length ones.
std::string InputFile::read_scalar_string(hid_t object, bool is_attribute, const std::string& description) const {
  const Handle type(require(is_attribute ? H5Aget_type(object) : H5Dget_type(object), "read the type of " + description),
                    H5Tclose);
  const Handle space(require(is_attribute ? H5Aget_space(object) : H5Dget_space(object), "read the shape of " + description),
                     H5Sclose);
  if (H5Tget_class(type.id()) != H5T_STRING || H5Sget_simple_extent_npoints(space.id()) != 1)
    throw error(description + " is not a string");
  auto read = [&](void* buffer) {
    require(is_attribute ? H5Aread(object, type.id(), buffer) : H5Dread(object, type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer),
            "read " + description);
  };
  if (H5Tis_variable_str(type.id()) > 0) {
    char* text = nullptr;
    read(&text);
    const std::string value = text ? text : "";
    H5Dvlen_reclaim(type.id(), space.id(), H5P_DEFAULT, &text);
    return value;
  }
  std::vector<char> text(H5Tget_size(type.id()) + 1, '\0');  // + 1: the writer left no room for a NUL
  read(text.data());
  return text.data();
}

hid_t InputFile::require(hid_t id, const std::string& what) const {
  if (id < 0) throw error("cannot " + what);
  return id;
}

std::runtime_error InputFile::error(const std::string& what) const { return std::runtime_error(path_ + ": " + what); }

}  // namespace veridem::h5
