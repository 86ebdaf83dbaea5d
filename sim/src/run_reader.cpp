#include "stresswave/sim/run_reader.hpp"

#include <stdexcept>
#include <type_traits>

#include <fmt/format.h>
#include <hdf5.h>

#include "hdf5_io.hpp"

namespace stresswave::sim {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::invalid_argument(fmt::format("{}: {}; allowed: a run.h5 written by `stresswave sim`", path, what));
}

using hdf5::Attribute;
using hdf5::Dataset;
using hdf5::Group;
using hdf5::Space;
using hdf5::Type;

std::string string_attribute(hid_t where, const char* name, const std::string& path) {
  if (H5Aexists(where, name) <= 0) fail(path, fmt::format("no attribute '{}'", name));
  Attribute attr(H5Aopen(where, name, H5P_DEFAULT));
  Type type(H5Aget_type(attr));
  if (H5Tget_class(type) != H5T_STRING) fail(path, fmt::format("attribute '{}' is not a string", name));
  if (H5Tis_variable_str(type) > 0) {
    char* text = nullptr;
    Type memory(H5Tget_native_type(type, H5T_DIR_ASCEND));
    if (H5Aread(attr, memory, &text) < 0) fail(path, fmt::format("cannot read attribute '{}'", name));
    std::string out = text ? text : "";
    H5free_memory(text);
    return out;
  }
  std::string out(H5Tget_size(type), '\0');
  if (H5Aread(attr, type, out.data()) < 0) fail(path, fmt::format("cannot read attribute '{}'", name));
  return out.substr(0, out.find('\0'));
}

std::vector<std::string> string_list_attribute(hid_t where, const char* name, const std::string& path) {
  if (H5Aexists(where, name) <= 0) fail(path, fmt::format("no attribute '{}'", name));
  Attribute attr(H5Aopen(where, name, H5P_DEFAULT));
  Space space(H5Aget_space(attr));
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  Type type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type, H5T_VARIABLE);
  std::vector<char*> texts(static_cast<std::size_t>(n), nullptr);
  if (H5Aread(attr, type, texts.data()) < 0) fail(path, fmt::format("attribute '{}' is not a list of strings", name));
  std::vector<std::string> out;
  for (char* t : texts) {
    out.emplace_back(t ? t : "");
    H5free_memory(t);
  }
  return out;
}

double number_attribute(hid_t where, const char* name, const std::string& path, const std::string& object) {
  if (H5Aexists(where, name) <= 0) fail(path, fmt::format("{} has no attribute '{}'", object, name));
  Attribute attr(H5Aopen(where, name, H5P_DEFAULT));
  double value = 0.0;
  if (H5Aread(attr, H5T_NATIVE_DOUBLE, &value) < 0) fail(path, fmt::format("cannot read {}/{}", object, name));
  return value;
}

// A dataset of `expected` values (any shape) read as `memory_type`.
template <typename T>
std::vector<T> dataset(hid_t where, const std::string& name, hid_t memory_type, std::size_t expected,
                       const std::string& path, const std::string& object) {
  if (H5Lexists(where, name.c_str(), H5P_DEFAULT) <= 0) fail(path, fmt::format("{} has no dataset '{}'", object, name));
  Dataset set(H5Dopen2(where, name.c_str(), H5P_DEFAULT));
  Space space(H5Dget_space(set));
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
  if (expected != 0 && n != expected)
    fail(path, fmt::format("{}/{} holds {} values, expected {}", object, name, n, expected));
  std::vector<T> out(n);
  if (n > 0 && H5Dread(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(path, fmt::format("cannot read {}/{}", object, name));
  return out;
}

// The group's members in name order (RunFile names them so that this is the write order).
std::vector<std::string> member_names(hid_t group) {
  H5G_info_t info;
  H5Gget_info(group, &info);
  std::vector<std::string> names;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    const ssize_t size = H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    std::string name(static_cast<std::size_t>(size) + 1, '\0');
    H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(size));
    names.push_back(name);
  }
  return names;
}

std::string snapshot_name(std::size_t index) { return fmt::format("{:05d}", index); }

}  // namespace

SnapshotView Snapshot::view() const {
  SnapshotView v{};
  v.time = time, v.dimension = dimension, v.n = n;
  for_each_snapshot_field([](const SnapshotField&, auto& pointer, const auto& values) {
    pointer = values.empty() ? nullptr : values.data();
  }, v, *this);
  return v;
}

RunReader::RunReader(const std::string& path) : path_(path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become exceptions, not printouts
  if (H5Fis_hdf5(path.c_str()) <= 0) fail(path, "cannot be opened as an HDF5 file");
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) fail(path, "cannot be opened as an HDF5 file");
  try {
    scene_text_ = string_attribute(file_, "scene", path);
    materials_ = string_list_attribute(file_, "materials", path);
    if (H5Lexists(file_, "snapshots", H5P_DEFAULT) <= 0) fail(path, "no group /snapshots");
    Group snapshots(H5Gopen2(file_, "snapshots", H5P_DEFAULT));
    const auto names = member_names(snapshots);
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (names[k] != snapshot_name(k)) fail(path, fmt::format("/snapshots/{} is out of sequence (expected {})", names[k], snapshot_name(k)));
      Group g(H5Gopen2(snapshots, names[k].c_str(), H5P_DEFAULT));
      times_.push_back(number_attribute(g, "time", path, "/snapshots/" + names[k]));
    }
  } catch (...) {
    H5Fclose(file_);
    throw;
  }
}

RunReader::~RunReader() {
  if (file_ >= 0) H5Fclose(file_);
}

Snapshot RunReader::snapshot(std::size_t index) const {
  if (index >= times_.size())
    throw std::out_of_range(fmt::format("{}: snapshot {} asked for, the file has {}", path_, index, times_.size()));
  const std::string object = "/snapshots/" + snapshot_name(index);
  Group g(H5Gopen2(file_, object.c_str(), H5P_DEFAULT));
  Snapshot s;
  s.time = times_[index];
  // N and the dimension from the geometry's N x D, then every field (for_each_snapshot_field).
  for_each_snapshot_field([&](const SnapshotField& f, auto&) {
    if (f.shape != SnapshotShape::points) return;
    if (H5Lexists(g, f.name, H5P_DEFAULT) <= 0) fail(path_, fmt::format("{} has no dataset '{}'", object, f.name));
    Dataset set(H5Dopen2(g, f.name, H5P_DEFAULT));
    Space space(H5Dget_space(set));
    hsize_t dims[2] = {0, 0};
    if (H5Sget_simple_extent_ndims(space) != 2 || H5Sget_simple_extent_dims(space, dims, nullptr) < 0 || dims[0] == 0)
      fail(path_, fmt::format("{}/{} does not hold N x D values", object, f.name));
    s.n = dims[0], s.dimension = static_cast<int>(dims[1]);
  }, s);
  for_each_snapshot_field([&](const SnapshotField& f, auto& values) {
    using T = typename std::decay_t<decltype(values)>::value_type;
    const std::size_t count = s.n * snapshot_components(f.shape, s.dimension);
    if (f.presence != SnapshotPresence::always && H5Lexists(g, f.name, H5P_DEFAULT) <= 0) {
      if (f.presence == SnapshotPresence::flag) values.assign(count, T{});
      return;
    }
    values = dataset<T>(g, f.name, hdf5::native_type<T>(), count, path_, object);
  }, s);
  for (int m : s.material)
    if (m < 0 || static_cast<std::size_t>(m) >= materials_.size())
      fail(path_, fmt::format("{}/material holds {}, the file names {} materials", object, m, materials_.size()));
  return s;
}

}  // namespace stresswave::sim
