#pragma once
// What the HDF5 writers of the sim module share (run.h5, the checkpoint): ids closed on scope
// exit, and datasets, attributes and groups written or thrown for.
#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>
#include <hdf5.h>

namespace stresswave::sim::hdf5 {

// An HDF5 id closed by `Close` when it goes out of scope, whatever throws in between.
template <herr_t (*Close)(hid_t)>
struct Handle {
  hid_t id;
  explicit Handle(hid_t i) : id(i) {}
  ~Handle() { if (id >= 0) Close(id); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  operator hid_t() const { return id; }
};
using Attribute = Handle<H5Aclose>;
using Type = Handle<H5Tclose>;
using Space = Handle<H5Sclose>;
using Dataset = Handle<H5Dclose>;
using Group = Handle<H5Gclose>;
using Properties = Handle<H5Pclose>;

// Why the last HDF5 call failed: the innermost message of its error stack, or of the system
// call beneath it ("File too large", "No space left on device") where there is one.
inline std::string failure_reason() {
  std::string reason;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* e, void* data) -> herr_t {
        if (n == 0 && e->desc) *static_cast<std::string*>(data) = e->desc;
        return 0;
      },
      &reason);
  const std::string system = "error message = '";
  if (const auto at = reason.find(system); at != std::string::npos) {
    const auto from = at + system.size();
    return reason.substr(from, reason.find('\'', from) - from);
  }
  return reason.empty() ? "no reason given" : reason;
}

inline void check(herr_t status, const char* what) {
  if (status < 0) throw std::runtime_error(fmt::format("HDF5: cannot write {}: {}", what, failure_reason()));
}

// The HDF5 type in memory of a particle field's values.
template <class T>
hid_t native_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  else if constexpr (std::is_same_v<T, int>) return H5T_NATIVE_INT;
  else {
    static_assert(std::is_same_v<T, char>);
    return H5T_NATIVE_CHAR;
  }
}

// `properties`: the dataset's creation properties (chunks, checksums), default if absent.
inline void write_dataset(hid_t where, const char* name, hid_t type, const void* data, std::vector<hsize_t> dims,
                          hid_t properties = H5P_DEFAULT) {
  Space space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
  Dataset set(H5Dcreate2(where, name, type, space, H5P_DEFAULT, properties, H5P_DEFAULT));
  if (set < 0) throw std::runtime_error(fmt::format("HDF5: cannot create dataset {}: {}", name, failure_reason()));
  check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), name);
}

inline void write_attribute(hid_t where, const char* name, double value) {
  Space space(H5Screate(H5S_SCALAR));
  Attribute attr(H5Acreate2(where, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT));
  check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), name);
}

inline void write_attribute(hid_t where, const char* name, const std::string& value) {
  Type type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type, std::max<std::size_t>(1, value.size()));
  Space space(H5Screate(H5S_SCALAR));
  Attribute attr(H5Acreate2(where, name, type, space, H5P_DEFAULT, H5P_DEFAULT));
  check(H5Awrite(attr, type, value.data()), name);
}

inline void write_attribute(hid_t where, const char* name, const std::vector<std::string>& values) {
  std::vector<const char*> pointers;
  for (const auto& v : values) pointers.push_back(v.c_str());
  Type type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type, H5T_VARIABLE);
  const hsize_t n = pointers.size();
  Space space(H5Screate_simple(1, &n, nullptr));
  Attribute attr(H5Acreate2(where, name, type, space, H5P_DEFAULT, H5P_DEFAULT));
  check(H5Awrite(attr, type, pointers.data()), name);
}

// Opens the group, creating it (and the groups on its path) if it is not there yet.
inline hid_t group(hid_t where, const std::string& name) {
  if (H5Lexists(where, name.c_str(), H5P_DEFAULT) > 0) return H5Gopen2(where, name.c_str(), H5P_DEFAULT);
  Properties links(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(links, 1);
  const hid_t g = H5Gcreate2(where, name.c_str(), links, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) throw std::runtime_error(fmt::format("HDF5: cannot create group {}: {}", name, failure_reason()));
  return g;
}

}  // namespace stresswave::sim::hdf5
