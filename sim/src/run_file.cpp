#include "stresswave/sim/run_file.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include <fmt/format.h>
#include <hdf5.h>

#include "hdf5_io.hpp"
#include "stresswave/sim/atomic_file.hpp"

namespace stresswave::sim {

using namespace hdf5;

namespace {

// HDF5 1.10 keeps a file whose close failed (its last writes refused: a full disk) open, and
// its exit handler then crashes closing it again. Every file here is closed by its owner, so
// the handler has nothing to do: it is not installed (this must come before any HDF5 call).
const bool hdf5_exit_handler_off = H5dont_atexit() >= 0;

struct SnapshotEntry {
  std::string name;
  double time;
  std::size_t n;
  std::vector<bool> present;  // for each snapshot field (for_each_snapshot_field), in its order
};

bool optional(const SnapshotField& f) {
  return f.presence == SnapshotPresence::strength || f.presence == SnapshotPresence::spall;
}

// The field's element type as XDMF names it, and its bytes.
template <class T>
std::pair<const char*, int> xdmf_number() {
  if constexpr (std::is_same_v<T, int>) return {"Int", 4};
  else if constexpr (std::is_same_v<T, char>) return {"Char", 1};
  else return {"Float", 8};
}

std::string xdmf_text(const std::vector<SnapshotEntry>& snapshots, int dimension) {
  std::string out =
      "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& s : snapshots) {
    const std::string at = "run.h5:/snapshots/" + s.name + "/";
    auto item = [&](const std::string& set, int columns, std::pair<const char*, int> number) {
      const std::string dims = columns > 1 ? fmt::format("{} {}", s.n, columns) : fmt::format("{}", s.n);
      return fmt::format(
          "     <DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" Format=\"HDF\">{}{}</DataItem>\n",
          dims, number.first, number.second, at, set);
    };
    out += fmt::format("   <Grid Name=\"{}\" GridType=\"Uniform\">\n    <Time Value=\"{:.9g}\"/>\n", s.name, s.time);
    out += fmt::format("    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\"/>\n", s.n);
    std::size_t k = 0;
    SnapshotView types{};
    for_each_snapshot_field([&](const SnapshotField& f, auto pointer) {
      const auto number = xdmf_number<std::remove_const_t<std::remove_pointer_t<decltype(pointer)>>>();
      const int columns = snapshot_components(f.shape, dimension);
      if (!s.present[k++]) return;
      if (f.shape == SnapshotShape::points && dimension == 1) {
        // XDMF has no 1-D geometry: x from the file, y = z = 0 from a function of it.
        out += "    <Geometry GeometryType=\"X_Y_Z\">\n" + item(f.name, 1, number);
        for (int c = 0; c < 2; ++c)
          out += fmt::format(
              "     <DataItem ItemType=\"Function\" Function=\"0 * $0\" Dimensions=\"{}\">\n {}     </DataItem>\n",
              s.n, item(f.name, 1, number));
        out += "    </Geometry>\n";
      } else if (f.shape == SnapshotShape::points) {
        out += fmt::format("    <Geometry GeometryType=\"{}\">\n", dimension == 2 ? "XY" : "XYZ") +
               item(f.name, columns, number) + "    </Geometry>\n";
      } else {
        const char* type = f.shape == SnapshotShape::vector ? "Vector" : f.shape == SnapshotShape::tensor6 ? "Tensor6" : "Scalar";
        out += fmt::format("    <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n", f.name, type) +
               item(f.name, columns, number) + "    </Attribute>\n";
      }
    }, types);
    out += "   </Grid>\n";
  }
  return out + "  </Grid>\n </Domain>\n</Xdmf>\n";
}

}  // namespace

struct RunFile::Impl {
  std::filesystem::path directory, h5_tmp;
  hid_t file = -1;
  int dimension = 0;
  std::vector<SnapshotEntry> snapshots;

  // Runs a write; an HDF5 failure in it (a full disk, a file size limit) becomes the
  // OutputError that names run.h5 and why.
  template <class Write>
  void guarded(Write&& write) {
    try {
      write();
    } catch (const OutputError&) {
      throw;
    } catch (const std::runtime_error& e) {
      throw OutputError(fmt::format("{}: cannot be written ({})", (directory / "run.h5").string(), e.what()));
    }
  }
};

RunFile::RunFile(const std::string& directory, const std::string& scene_text,
                 const std::vector<std::string>& material_names)
    : impl_(std::make_unique<Impl>()) {
  impl_->directory = directory;
  impl_->h5_tmp = partial_name((impl_->directory / "run.h5").string());
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported as exceptions, not printed
  impl_->file = H5Fcreate(impl_->h5_tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (impl_->file < 0)
    throw OutputError(fmt::format("{}: cannot be created ({})", impl_->h5_tmp.string(), failure_reason()));
  impl_->guarded([&] {
    write_attribute(impl_->file, "scene", scene_text);
    write_attribute(impl_->file, "materials", material_names);
    Group snapshots(group(impl_->file, "snapshots"));
  });
}

RunFile::RunFile(const std::string& directory, const std::string& scene_text,
                 const std::vector<std::string>& material_names, const std::string& checkpoint_path)
    : RunFile(directory, scene_text, material_names) {
  Handle<H5Fclose> checkpoint(H5Fopen(checkpoint_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (checkpoint < 0) throw std::runtime_error("cannot open " + checkpoint_path);
  for (const std::string name : {"snapshots", "shadowgraph"}) {
    const std::string from = "outputs/" + name;
    if (H5Lexists(checkpoint, "outputs", H5P_DEFAULT) <= 0 || H5Lexists(checkpoint, from.c_str(), H5P_DEFAULT) <= 0) continue;
    Group source(H5Gopen2(checkpoint, from.c_str(), H5P_DEFAULT));
    Group target(group(impl_->file, name));
    H5G_info_t info;
    check(H5Gget_info(source, &info), from.c_str());
    for (hsize_t k = 0; k < info.nlinks; ++k) {  // in name order: 00000, 00001, ...
      char child[256] = {};
      H5Lget_name_by_idx(source, ".", H5_INDEX_NAME, H5_ITER_INC, k, child, sizeof child, H5P_DEFAULT);
      check(H5Ocopy(source, child, target, child, H5P_DEFAULT, H5P_DEFAULT), child);
      if (name != "snapshots") continue;
      Group snapshot(H5Gopen2(target, child, H5P_DEFAULT));
      Attribute time(H5Aopen(snapshot, "time", H5P_DEFAULT));
      double t = 0.0;
      check(H5Aread(time, H5T_NATIVE_DOUBLE, &t), "time");
      Dataset position(H5Dopen2(snapshot, "position", H5P_DEFAULT));
      Space space(H5Dget_space(position));
      hsize_t dims[2] = {0, 1};
      H5Sget_simple_extent_dims(space, dims, nullptr);
      impl_->dimension = static_cast<int>(dims[1]);
      std::vector<bool> present;
      SnapshotView types{};
      for_each_snapshot_field([&](const SnapshotField& f, auto) {
        present.push_back(!optional(f) || H5Lexists(snapshot, f.name, H5P_DEFAULT) > 0);
      }, types);
      impl_->snapshots.push_back({child, t, dims[0], present});
    }
  }
}

RunFile::~RunFile() {
  if (impl_->file >= 0) {
    H5Fclose(impl_->file);
    std::filesystem::remove(impl_->h5_tmp);
  }
}

void RunFile::write_snapshot(const SnapshotView& s) {
  impl_->dimension = s.dimension;
  const std::string name = fmt::format("{:05d}", impl_->snapshots.size());
  std::vector<bool> present;
  impl_->guarded([&] {
    Group snapshots(group(impl_->file, "snapshots"));
    Group g(group(snapshots, name));
    write_attribute(g, "time", s.time);
    for_each_snapshot_field([&](const SnapshotField& f, const auto* values) {
      using T = std::remove_const_t<std::remove_pointer_t<decltype(values)>>;
      const hsize_t c = snapshot_components(f.shape, s.dimension);
      if (!values && optional(f)) return present.push_back(false);
      present.push_back(true);
      const std::vector<T> zeros(values || f.presence != SnapshotPresence::flag ? 0 : s.n * c, T{});
      const std::vector<hsize_t> dims = f.shape == SnapshotShape::scalar ? std::vector<hsize_t>{s.n} : std::vector<hsize_t>{s.n, c};
      write_dataset(g, f.name, native_type<T>(), values ? values : zeros.data(), dims);
    }, s);
    check(H5Fflush(impl_->file, H5F_SCOPE_GLOBAL), "the snapshot");  // a full disk is found here
  });
  impl_->snapshots.push_back({name, s.time, s.n, present});
}

void RunFile::write_gauges(const std::vector<GaugeTrace>& gauges) {
  if (gauges.empty()) return;
  impl_->guarded([&] {
    Group root(group(impl_->file, "gauges"));
    for (const auto& trace : gauges) {
      Group g(group(root, trace.name));
      write_attribute(g, "quantity", trace.quantity);
      write_dataset(g, "time", H5T_NATIVE_DOUBLE, trace.time.data(), {trace.time.size()});
      write_dataset(g, "value", H5T_NATIVE_DOUBLE, trace.value.data(), {trace.value.size()});
      Dataset value(H5Dopen2(g, "value", H5P_DEFAULT));
      write_attribute(value, "unit", trace.unit);
    }
  });
}

void RunFile::write_image(const std::string& group_name, const std::string& name,
                          const std::vector<float>& pixels, std::size_t rows, std::size_t cols,
                          double time, double pixel_size) {
  impl_->guarded([&] {
    Group g(group(impl_->file, group_name));
    write_dataset(g, name.c_str(), H5T_NATIVE_FLOAT, pixels.data(), {rows, cols});
    Dataset set(H5Dopen2(g, name.c_str(), H5P_DEFAULT));
    write_attribute(set, "time", time);
    write_attribute(set, "pixel_size", pixel_size);
  });
}

std::size_t RunFile::snapshot_count() const { return impl_->snapshots.size(); }

void RunFile::copy_outputs_to(std::int64_t hdf5_group) const {
  impl_->guarded([&] { check(H5Fflush(impl_->file, H5F_SCOPE_GLOBAL), "run.h5"); });
  for (const char* name : {"snapshots", "shadowgraph"})
    if (H5Lexists(impl_->file, name, H5P_DEFAULT) > 0)
      check(H5Ocopy(impl_->file, name, static_cast<hid_t>(hdf5_group), name, H5P_DEFAULT, H5P_DEFAULT), name);
}

void RunFile::commit() {
  // The close writes what HDF5 still holds: it can fail as a write does.
  const herr_t closed = H5Fclose(impl_->file);
  impl_->file = -1;
  if (closed < 0) {
    const std::string reason = failure_reason();
    std::filesystem::remove(impl_->h5_tmp);
    throw OutputError(fmt::format("{}: cannot be written (HDF5: closing it: {})", (impl_->directory / "run.h5").string(), reason));
  }
  commit_partial(impl_->h5_tmp.string(), (impl_->directory / "run.h5").string());
  write_file_atomically((impl_->directory / "run.xdmf").string(), xdmf_text(impl_->snapshots, impl_->dimension));
}

}  // namespace stresswave::sim
