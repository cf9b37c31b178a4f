#include "tessera/io/hdf5_file.hpp"

#include <algorithm>
#include <cstring>

namespace tessera::hdf5 {

namespace {

// The most specific description on HDF5's error stack, in brackets, or "" (and clears it).
std::string innermost_reason() {
  std::string reason;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned, const H5E_error2_t* error, void* out) -> herr_t {
        auto& text = *static_cast<std::string*>(out);
        if (text.empty() && error->desc != nullptr) text = error->desc;
        return 0;
      },
      &reason);
  H5Eclear2(H5E_DEFAULT);
  return reason.empty() ? std::string() : " (" + reason + ")";
}

void silence_error_printing() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

}  // namespace

Hdf5Failure::Hdf5Failure(const std::string& action)
    : std::runtime_error("HDF5 could not " + action + innermost_reason()) {}

Handle create_file(const std::string& path) {
  silence_error_printing();
  return Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                "create the file");
}

Handle open_file(const std::string& path) {
  silence_error_printing();
  return Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose,
                "open it as an HDF5 file");
}

void create_group(hid_t file, const std::string& name) {
  Handle group(H5Gcreate2(file, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
               "create group " + name);
}

Handle open_group(hid_t file, const std::string& name) {
  return Handle(H5Gopen2(file, name.c_str(), H5P_DEFAULT), H5Gclose, "open group " + name);
}

bool has_object(hid_t file, const std::string& name) {
  // H5Lexists needs every parent group to exist, so walk the path one component at a time.
  for (std::size_t end = name.find('/', 1);; end = name.find('/', end + 1)) {
    if (H5Lexists(file, name.substr(0, end).c_str(), H5P_DEFAULT) <= 0) return false;
    if (end == std::string::npos) return true;
  }
}

Handle open_dataset(hid_t file, const std::string& name) {
  if (!has_object(file, name)) throw std::runtime_error("it has no dataset " + name);
  return Handle(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose, "open " + name);
}

std::vector<hsize_t> dataset_dims(hid_t set, const std::string& name) {
  Handle space(H5Dget_space(set), H5Sclose, "get the dataspace of " + name);
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) throw Hdf5Failure("get the rank of " + name);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  check(H5Sget_simple_extent_dims(space, dims.data(), nullptr),
        "get the dimensions of " + name);
  return dims;
}

Handle string_type(std::size_t width) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "create a string type");
  check(H5Tset_size(type, std::max<std::size_t>(width, 1)), "size a string type");
  check(H5Tset_strpad(type, H5T_STR_NULLPAD), "pad a string type");
  return type;
}

void write_strings(hid_t file, const std::string& name, const std::vector<std::string>& strings) {
  std::size_t width = 1;
  for (const auto& s : strings) width = std::max(width, s.size());
  std::string packed(width * strings.size(), '\0');
  for (std::size_t i = 0; i < strings.size(); ++i) strings[i].copy(&packed[i * width], width);
  Handle type = string_type(width);
  const hsize_t count = strings.size();
  Handle space(H5Screate_simple(1, &count, nullptr), H5Sclose, "create the dataspace of " + name);
  Handle set(H5Dcreate2(file, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose, "create dataset " + name);
  if (count > 0)
    check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, packed.data()),
          "write dataset " + name);
}

std::vector<std::string> read_strings(hid_t file, const std::string& name) {
  Handle set = open_dataset(file, name);
  const auto dims = dataset_dims(set, name);
  Handle type(H5Dget_type(set), H5Tclose, "get the type of " + name);
  if (dims.size() != 1 || H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) != 0)
    throw std::runtime_error(name + " is not a list of fixed-length strings");
  const std::size_t width = H5Tget_size(type);
  std::string packed(width * dims[0], '\0');
  Handle memory_type = string_type(width);
  if (dims[0] > 0)
    check(H5Dread(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, packed.data()),
          "read " + name);
  std::vector<std::string> strings;
  for (std::size_t i = 0; i < dims[0]; ++i) {
    std::string s = packed.substr(i * width, width);
    s.resize(std::strlen(s.c_str()));
    strings.push_back(std::move(s));
  }
  return strings;
}

void write_attribute(hid_t object, const std::string& name, const std::string& value) {
  Handle type = string_type(value.size());
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "create a scalar dataspace");
  Handle attribute(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                   H5Aclose, "create attribute " + name);
  check(H5Awrite(attribute, type, value.c_str()), "write attribute " + name);
}

std::string read_string_attribute_or_empty(hid_t object, const std::string& name) {
  if (H5Aexists(object, name.c_str()) <= 0) return "";
  Handle attribute(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose,
                   "open attribute " + name);
  Handle type(H5Aget_type(attribute), H5Tclose, "get the type of attribute " + name);
  if (H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) != 0) return "";
  std::string value(H5Tget_size(type), '\0');
  check(H5Aread(attribute, type, value.data()), "read attribute " + name);
  value.resize(std::strlen(value.c_str()));
  return value;
}

}  // namespace tessera::hdf5
