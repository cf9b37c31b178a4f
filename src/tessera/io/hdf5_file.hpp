#pragma once
// Small RAII plumbing over the HDF5 C API for Tessera's own files (snapshots, checkpoints):
// handles that close themselves; whole datasets of numbers (any shape, little-endian, fixed
// width) and of fixed-length strings; scalar attributes. Every failure throws
// std::runtime_error (Hdf5Failure when HDF5 itself failed, naming what was being done and
// HDF5's most specific reason), which the callers turn into an InputError naming the file.
#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tessera::hdf5 {

class Hdf5Failure : public std::runtime_error {
 public:
  explicit Hdf5Failure(const std::string& action);
};

inline void check(herr_t status, const std::string& action) {
  if (status < 0) throw Hdf5Failure(action);
}

// An HDF5 identifier, closed when it goes out of scope.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const std::string& action) : id_(id), close_(close) {
    if (id_ < 0) throw Hdf5Failure(action);
  }
  Handle(Handle&& other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID)), close_(other.close_) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// In-memory and on-disk (little-endian, fixed width) types of a C++ element type.
template <class T>
struct Type;
template <>
struct Type<double> {
  static hid_t memory() { return H5T_NATIVE_DOUBLE; }
  static hid_t file() { return H5T_IEEE_F64LE; }
};
template <>
struct Type<int> {
  static hid_t memory() { return H5T_NATIVE_INT; }
  static hid_t file() { return H5T_STD_I32LE; }
};
template <>
struct Type<long> {
  static hid_t memory() { return H5T_NATIVE_LONG; }
  static hid_t file() { return H5T_STD_I64LE; }
};
template <>
struct Type<std::uint8_t> {
  static hid_t memory() { return H5T_NATIVE_UINT8; }
  static hid_t file() { return H5T_STD_U8LE; }
};

// Both report through exceptions, never by printing HDF5's error stack to stderr.
Handle create_file(const std::string& path);  // truncates
Handle open_file(const std::string& path);    // read-only

void create_group(hid_t file, const std::string& name);
Handle open_group(hid_t file, const std::string& name);

// Whether `name` (an absolute path such as /fields/x) exists, its parent groups included.
bool has_object(hid_t file, const std::string& name);
Handle open_dataset(hid_t file, const std::string& name);  // throws when there is none
std::vector<hsize_t> dataset_dims(hid_t set, const std::string& name);

// A fixed-length, null-padded string type of `width` characters (at least 1).
Handle string_type(std::size_t width);

template <class T>
void write_array(hid_t file, const std::string& name, const std::vector<T>& data,
                 const std::vector<hsize_t>& dims) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose,
               "create the dataspace of " + name);
  Handle set(H5Dcreate2(file, name.c_str(), Type<T>::file(), space, H5P_DEFAULT, H5P_DEFAULT,
                        H5P_DEFAULT),
             H5Dclose, "create dataset " + name);
  if (!data.empty())
    check(H5Dwrite(set, Type<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()),
          "write dataset " + name);
}

template <class T>
void write_vector(hid_t file, const std::string& name, const std::vector<T>& data) {
  write_array(file, name, data, {data.size()});
}

void write_strings(hid_t file, const std::string& name, const std::vector<std::string>& strings);

// All `count` values of an open dataset.
template <class T>
std::vector<T> read_values(hid_t set, const std::string& name, std::size_t count) {
  std::vector<T> data(count);
  if (count > 0)
    check(H5Dread(set, Type<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()),
          "read " + name);
  return data;
}

// A whole dataset of any shape, flattened.
template <class T>
std::vector<T> read_flattened(hid_t file, const std::string& name) {
  Handle set = open_dataset(file, name);
  std::size_t count = 1;
  for (hsize_t extent : dataset_dims(set, name)) count *= extent;
  return read_values<T>(set, name, count);
}

// A one-dimensional dataset.
template <class T>
std::vector<T> read_vector(hid_t file, const std::string& name) {
  Handle set = open_dataset(file, name);
  const std::vector<hsize_t> dims = dataset_dims(set, name);
  if (dims.size() != 1) throw std::runtime_error(name + " is not one-dimensional");
  return read_values<T>(set, name, dims[0]);
}

// A one-dimensional dataset of `count` entries.
template <class T>
std::vector<T> read_vector(hid_t file, const std::string& name, std::size_t count) {
  std::vector<T> data = read_vector<T>(file, name);
  if (data.size() != count)
    throw std::runtime_error(name + " holds " + std::to_string(data.size()) + " entries, not " +
                             std::to_string(count));
  return data;
}

std::vector<std::string> read_strings(hid_t file, const std::string& name);

template <class T>
void write_attribute(hid_t object, const std::string& name, T value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "create a scalar dataspace");
  Handle attribute(
      H5Acreate2(object, name.c_str(), Type<T>::file(), space, H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose, "create attribute " + name);
  check(H5Awrite(attribute, Type<T>::memory(), &value), "write attribute " + name);
}

void write_attribute(hid_t object, const std::string& name, const std::string& value);

template <class T>
T read_attribute(hid_t object, const std::string& name) {
  if (H5Aexists(object, name.c_str()) <= 0)
    throw std::runtime_error("it has no attribute " + name);
  Handle attribute(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose,
                   "open attribute " + name);
  T value{};
  check(H5Aread(attribute, Type<T>::memory(), &value), "read attribute " + name);
  return value;
}

// A fixed-length string attribute, or "" when there is none (or it is not one).
std::string read_string_attribute_or_empty(hid_t object, const std::string& name);

}  // namespace tessera::hdf5
