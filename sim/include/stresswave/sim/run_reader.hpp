#pragma once
// Reading run.h5 back (the layout RunFile writes, layout in docs/scene-format.md): the scene text, the
// material names, the snapshot times and any snapshot's particle fields (the virtual gauges
// are read by the gauges module, as traces).
// Snapshots are read one at a time, on demand, so a long run's file need not fit in memory.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "stresswave/sim/simulation.hpp"

namespace stresswave::sim {

// One snapshot's particle fields (those of for_each_snapshot_field, simulation.hpp), owned;
// vectors are flat N x components arrays.
struct Snapshot {
  double time = 0.0;
  int dimension = 0;
  std::size_t n = 0;
  std::vector<double> position, velocity, density, pressure, specific_energy, smoothing_length, mass;
  std::vector<int> material;
  std::vector<char> spalled;  // all 0 in files written before the field existed
  std::vector<double> deviatoric_stress, plastic_strain;  // 6 per particle, 1; empty without strength
  std::vector<double> damage;  // empty where no material of the run can spall

  // The non-owning view the shadowgraph functions take; valid while this Snapshot lives.
  SnapshotView view() const;
};

class RunReader {
 public:
  // Opens `path` (a run.h5); a file that cannot be opened, or that lacks the layout's root
  // attributes or a snapshot's `time`, throws std::invalid_argument naming the file and what
  // is missing.
  explicit RunReader(const std::string& path);
  ~RunReader();
  RunReader(const RunReader&) = delete;
  RunReader& operator=(const RunReader&) = delete;

  const std::string& scene_text() const { return scene_text_; }
  const std::vector<std::string>& materials() const { return materials_; }
  // The snapshots' times in file order (/snapshots/00000, 00001, ...).
  const std::vector<double>& snapshot_times() const { return times_; }

  // Throws std::out_of_range for an index past the last snapshot, std::invalid_argument for a
  // dataset that is missing or has the wrong size.
  Snapshot snapshot(std::size_t index) const;

 private:
  std::string path_;
  std::int64_t file_ = -1;  // an HDF5 hid_t, kept out of this header
  std::string scene_text_;
  std::vector<std::string> materials_;
  std::vector<double> times_;
};

}  // namespace stresswave::sim
