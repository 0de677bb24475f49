#include "veridem/io/h5_file.hpp"

#include <cstdio>
#include <stdexcept>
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

void OutputFile::commit() {
  check_status(H5Fflush(file_.id(), H5F_SCOPE_GLOBAL), "flush " + temporary_);
  file_ = Handle();
  if (std::rename(temporary_.c_str(), destination_.c_str()) != 0)
    throw std::runtime_error("cannot rename " + temporary_ + " to " + destination_);
  committed_ = true;
}

}  // namespace veridem::h5
