// Checkpoint and resume, done for real: `stresswave sim` is started, killed (SIGKILL at three
// moments, SIGINT, SIGTERM) and resumed with --resume, and the final run.h5 must hold, dataset
// for dataset and byte for byte, what an uninterrupted run of the same scene writes. The scene
// is the free gas surface against PMMA at 0.3 mm (1D, about 700 particles, half a second on
// one thread), with four snapshots and a gauge, checkpointed every 20 ms of wall time. The
// SIGKILL test is also done on scenes with mirrors: the spherical Sedov blast (axisymmetric,
// 800 rings at 25 mm, half a second), whose axis ghosts and normaliser go from step to step, and
// the same blast in 3D on an octant with three mirror planes.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include <hdf5.h>
#include <nlohmann/json.hpp>

#include "command_runner.hpp"
#include "temp_path.hpp"

extern char** environ;

using namespace stresswave::test;
namespace fs = std::filesystem;

namespace {

// A scene file and its --set overrides, with two datasets its run.h5 must hold.
struct Scene {
  std::string file;
  std::vector<std::string> settings;
  std::vector<std::string> expected;
};

const Scene free_gas = {std::string(STRESSWAVE_SOURCE_DIR) + "/data/scenes/jwl_pmma_1d_free_gas.toml",
                        {"--set", "scene.outputs=[0.0, 5.0e-6, 1.0e-5]", "--set", "sph.spacing=3e-4"},
                        {"snapshots/00003/position", "gauges/plate_25mm/value"}};
// One thread: these runs are short, and two threads on a busy machine wait on each other.
const Scene sedov_rings = {std::string(STRESSWAVE_SOURCE_DIR) + "/data/scenes/sedov_spherical.toml",
                           {"--set", "sph.spacing=0.025", "--threads", "1"},
                           {"snapshots/00002/position", "snapshots/00002/density"}};
// 3D, three mirror planes meeting at the blast's centre: their ghosts are chosen at each build.
const Scene sedov_octant = {std::string(STRESSWAVE_SOURCE_DIR) + "/data/scenes/sedov_octant_3d.toml",
                            {"--set", "sph.spacing=0.04", "--threads", "1"},
                            {"snapshots/00002/position", "snapshots/00002/density"}};
const Scene pmma_corner = {std::string(STRESSWAVE_SOURCE_DIR) + "/data/scenes/pmma_corner.toml",
                           {"--set", "sph.spacing=4e-3", "--set", "scene.t_end=2e-5", "--set", "scene.outputs=[0.0, 1e-5]",
                            "--set", "shadowgraph.times=[1e-5]", "--threads", "1"},
                           {"snapshots/00002/position", "gauges/piezo/value"}};
// The same with the viscosity switch and the Balsara limiter: alpha_i and the limiter's f_i of
// the evaluation before are state the checkpoint must hold.
Scene with_switch(Scene scene) {
  for (const char* s : {"sph.viscosity_switch=\"morris_monaghan\"", "sph.balsara=true"})
    scene.settings.insert(scene.settings.end(), {"--set", s});
  return scene;
}
const Scene pmma_corner_switch = with_switch(pmma_corner);

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = temp_path(name);
  fs::remove_all(dir);
  return dir;
}

// `stresswave sim SCENE --out DIR` with the settings above and `extra`, started in the
// background; stdout and stderr go to DIR.log.
pid_t start_sim(const Scene& scene, const fs::path& out, const std::vector<std::string>& extra) {
  std::vector<std::string> args = {STRESSWAVE_EXE, "sim", scene.file, "--out", out.string()};
  args.insert(args.end(), scene.settings.begin(), scene.settings.end());
  args.insert(args.end(), extra.begin(), extra.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  const std::string log = out.string() + ".log";
  posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, STRESSWAVE_EXE, &files, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&files);
  return pid;
}

// The exit code, or 128 + the signal that ended it.
int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

pid_t start_sim(const fs::path& out, const std::vector<std::string>& extra) { return start_sim(free_gas, out, extra); }

int run_sim(const Scene& scene, const fs::path& out, const std::vector<std::string>& extra = {}) {
  return wait_for(start_sim(scene, out, extra));
}
int run_sim(const fs::path& out, const std::vector<std::string>& extra = {}) { return run_sim(free_gas, out, extra); }

// The simulated time of the checkpoint in `out`, or -1 while there is none.
double checkpoint_time(const fs::path& out) {
  const fs::path path = out / "checkpoint.h5";
  if (!fs::exists(path)) return -1.0;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return -1.0;
  double t = -1.0;
  const hid_t attr = H5Aopen_by_name(f, "state", "time", H5P_DEFAULT, H5P_DEFAULT);
  if (attr >= 0) H5Aread(attr, H5T_NATIVE_DOUBLE, &t), H5Aclose(attr);
  H5Fclose(f);
  return t;
}

// Waits until the run has checkpointed at a time past `t`; false if it ended first.
bool running_past(pid_t pid, const fs::path& out, double t) {
  while (checkpoint_time(out) <= t) {
    if (waitpid(pid, nullptr, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

// Waits until the run has written `file`, then `delay` more; false if it ended first.
bool running_after(pid_t pid, const fs::path& file, std::chrono::milliseconds delay) {
  while (!fs::exists(file)) {
    if (waitpid(pid, nullptr, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(delay);
  return waitpid(pid, nullptr, WNOHANG) == 0;
}

// Every dataset of an HDF5 file, by path, as its raw bytes, and every snapshot's time.
std::map<std::string, std::string> datasets(const fs::path& file) {
  std::map<std::string, std::string> out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << file;
  if (f < 0) return out;
  H5Ovisit(
      f, H5_INDEX_NAME, H5_ITER_INC,
      [](hid_t root, const char* name, const H5O_info_t* info, void* data) -> herr_t {
        auto& map = *static_cast<std::map<std::string, std::string>*>(data);
        if (info->type == H5O_TYPE_DATASET) {
          const hid_t set = H5Dopen2(root, name, H5P_DEFAULT);
          const hid_t type = H5Dget_type(set);
          std::string bytes(H5Dget_storage_size(set), '\0');
          const hssize_t n = H5Sget_simple_extent_npoints(H5Dget_space(set));
          bytes.resize(static_cast<std::size_t>(n) * H5Tget_size(type));
          H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
          map[name] = bytes;
          H5Tclose(type);
          H5Dclose(set);
        } else if (info->type == H5O_TYPE_GROUP && H5Aexists_by_name(root, name, "time", H5P_DEFAULT) > 0) {
          double t = 0.0;
          const hid_t attr = H5Aopen_by_name(root, name, "time", H5P_DEFAULT, H5P_DEFAULT);
          H5Aread(attr, H5T_NATIVE_DOUBLE, &t);
          H5Aclose(attr);
          map[std::string(name) + "@time"] = std::string(reinterpret_cast<const char*>(&t), sizeof t);
        }
        return 0;
      },
      &out);
  H5Fclose(f);
  return out;
}

void expect_same_datasets(const fs::path& reference, const fs::path& resumed, const Scene& scene = free_gas) {
  const auto a = datasets(reference), b = datasets(resumed);
  ASSERT_GT(a.size(), 20u) << "three or four snapshots of 9 fields";
  for (const auto& name : scene.expected) EXPECT_EQ(a.count(name), 1u) << name;
  for (const auto& [name, bytes] : a) {
    ASSERT_EQ(b.count(name), 1u) << name << " missing from " << resumed;
    EXPECT_TRUE(b.at(name) == bytes) << name << " differs";
  }
  EXPECT_EQ(a.size(), b.size());
}

// Where a dataset's data begins in the file: its contiguous storage or its first chunk.
haddr_t data_offset(const fs::path& file, const char* name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t set = H5Dopen2(f, name, H5P_DEFAULT);
  haddr_t at = H5Dget_offset(set);
  if (at == HADDR_UNDEF) {
    hsize_t origin[2] = {0, 0}, size = 0;
    unsigned mask = 0;
    const hid_t space = H5Dget_space(set);
    H5Dget_chunk_info(set, space, 0, origin, &mask, &at, &size);
    H5Sclose(space);
  }
  H5Dclose(set);
  H5Fclose(f);
  EXPECT_NE(at, HADDR_UNDEF) << name;
  return at;
}

void flip_bytes(const fs::path& file, haddr_t at) {
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(static_cast<std::streamoff>(at));
  char bytes[8];
  f.read(bytes, 8);
  for (char& b : bytes) b = static_cast<char>(~b);
  f.seekp(static_cast<std::streamoff>(at));
  f.write(bytes, 8);
}

nlohmann::json summary(const fs::path& out) { return nlohmann::json::parse(slurp(out / "summary.json")); }

// One uninterrupted run of a scene.
fs::path uninterrupted(const Scene& scene, const std::string& name) {
  const fs::path dir = fresh_dir(name);
  EXPECT_EQ(run_sim(scene, dir, {"--set", "scene.checkpoint_every=0"}), 0) << slurp(dir.string() + ".log");
  return dir;
}

// The free gas scene's, made once for all the tests of this file.
const fs::path& reference() {
  static const fs::path out = uninterrupted(free_gas, "reference");
  return out;
}

// Killed with SIGKILL once past each of the checkpoint times `moments`, resumed each time,
// run.h5 compared with the uninterrupted run's. A checkpoint at every step: with one every
// 20 ms of wall time a fast machine could finish the run before writing one past t.
void expect_resumed_after_sigkill_to_the_bit(const Scene& scene, const fs::path& reference,
                                             const std::vector<double>& moments) {
  const std::string every_step = "scene.checkpoint_every=1e-9";
  for (double t : moments) {
    const fs::path out = fresh_dir("killed_" + fs::path(scene.file).stem().string() + "_" + std::to_string(t));
    const pid_t pid = start_sim(scene, out, {"--set", every_step});
    ASSERT_TRUE(running_past(pid, out, t)) << "the run ended before it could be killed past t = " << t;
    kill(pid, SIGKILL);
    EXPECT_EQ(wait_for(pid), 128 + SIGKILL);
    EXPECT_FALSE(fs::exists(out / "summary.json"));
    ASSERT_EQ(run_sim(scene, out, {"--set", every_step, "--resume"}), 0)
        << slurp(out.string() + ".log");
    EXPECT_EQ(summary(out)["status"], "ok");
    EXPECT_FALSE(fs::exists(out / "checkpoint.h5")) << "a finished run leaves nothing to resume";
    expect_same_datasets(reference / "run.h5", out / "run.h5", scene);
  }
}

}  // namespace

TEST(Checkpoint, ResumedAfterSigkillAtThreeMomentsGivesTheUninterruptedRunToTheBit) {
  // Killed after its first checkpoint, after one past the second snapshot (5 us), and after one
  // past the third (10 us): each time at whatever point of a step or of a checkpoint's write
  // the run had reached.
  expect_resumed_after_sigkill_to_the_bit(free_gas, reference(), {0.0, 6.0e-6, 1.1e-5});
}

TEST(Checkpoint, AxisymmetricScenesResumedAfterSigkillGiveTheUninterruptedRunToTheBit) {
  // The Sedov blast (summed density: R = r): after the first checkpoint, past the snapshot at
  // 0.03, and halfway to the last at 0.09.
  expect_resumed_after_sigkill_to_the_bit(sedov_rings, uninterrupted(sedov_rings, "sedov_reference"),
                                          {0.0, 0.035, 0.06});
  // The paper's corner, coarse (integrated density: R the kernel-weighted radius; an axis
  // that is also domain.mirror_y, and a shadowgraph): around the snapshot at 10 us.
  expect_resumed_after_sigkill_to_the_bit(pmma_corner, uninterrupted(pmma_corner, "corner_reference"),
                                          {0.0, 6.0e-6, 1.2e-5});
}

TEST(Checkpoint, MirrorPlanesIn3DResumeToTheBit) {
  expect_resumed_after_sigkill_to_the_bit(sedov_octant, uninterrupted(sedov_octant, "octant_reference"),
                                          {0.0, 0.035, 0.06});
}

TEST(Checkpoint, TheViscositySwitchResumesToTheBit) {
  expect_resumed_after_sigkill_to_the_bit(pmma_corner_switch, uninterrupted(pmma_corner_switch, "corner_switch_reference"),
                                          {6.0e-6});
}

TEST(Checkpoint, SigintAndSigtermCheckpointReportInterruptedAndResumeToTheBit) {
  const auto& ref = reference();
  for (int signal : {SIGINT, SIGTERM}) {
    const fs::path out = fresh_dir("signal_" + std::to_string(signal));
    // checkpoint_every = 0: the only checkpoint is the one the signal asks for.
    const pid_t pid = start_sim(out, {"--set", "scene.checkpoint_every=0"});
    ASSERT_TRUE(running_after(pid, out / "run.h5.partial", std::chrono::milliseconds(10)))
        << "the run ended before the signal";
    kill(pid, signal);
    EXPECT_EQ(wait_for(pid), 128 + signal) << slurp(out.string() + ".log");
    const auto s = summary(out);
    EXPECT_EQ(s["status"], "interrupted");
    EXPECT_LT(s["t_end"].get<double>(), 1.5e-5);
    EXPECT_TRUE(fs::exists(out / "checkpoint.h5"));
    EXPECT_TRUE(fs::exists(out / "run.xdmf"));
    EXPECT_FALSE(datasets(out / "run.h5").empty()) << "the outputs so far are a valid run.h5";
    ASSERT_EQ(run_sim(out, {"--set", "scene.checkpoint_every=0", "--resume"}), 0) << slurp(out.string() + ".log");
    EXPECT_EQ(summary(out)["status"], "ok");
    expect_same_datasets(ref / "run.h5", out / "run.h5");
  }
}

TEST(Checkpoint, ResumeRefusesAMissingDamagedOrForeignCheckpointWithOneLine) {
  const std::string base = "sim '" + free_gas.file + "' --set 'scene.outputs=[0.0, 5.0e-6, 1.0e-5]' --set sph.spacing=3e-4";
  const fs::path empty = fresh_dir("no_checkpoint");
  Outcome r = run_stresswave(base + " --out '" + empty.string() + "' --resume");
  EXPECT_EQ(r.code, 2) << r.err;
  expect_one_line(r.err);
  EXPECT_NE(r.err.find("checkpoint.h5"), std::string::npos) << r.err;

  // A checkpoint to damage and to resume with another scene.
  const fs::path out = fresh_dir("foreign");
  const pid_t pid = start_sim(out, {"--set", "scene.checkpoint_every=0"});
  ASSERT_TRUE(running_after(pid, out / "run.h5.partial", std::chrono::milliseconds(10)));
  kill(pid, SIGINT);
  ASSERT_EQ(wait_for(pid), 130);
  r = run_stresswave(base + " --set sph.cfl=0.2 --out '" + out.string() + "' --resume");
  EXPECT_EQ(r.code, 2) << r.err;
  expect_one_line(r.err);
  EXPECT_NE(r.err.find("differ"), std::string::npos) << r.err;

  // Damage: bytes flipped in the particles' positions (checksummed chunks), in the copy of a
  // snapshot (the outputs' digest), and the file cut short.
  const fs::path pristine = out / "pristine.h5";
  fs::copy_file(out / "checkpoint.h5", pristine);
  for (const char* dataset : {"/state/particles/position", "/outputs/snapshots/00000/density"}) {
    fs::copy_file(pristine, out / "checkpoint.h5", fs::copy_options::overwrite_existing);
    flip_bytes(out / "checkpoint.h5", data_offset(out / "checkpoint.h5", dataset) + 16);
    r = run_stresswave(base + " --out '" + out.string() + "' --resume");
    EXPECT_EQ(r.code, 2) << dataset << ": " << r.err;
    expect_one_line(r.err);
  }
  fs::copy_file(pristine, out / "checkpoint.h5", fs::copy_options::overwrite_existing);
  fs::resize_file(out / "checkpoint.h5", fs::file_size(pristine) / 3);
  r = run_stresswave(base + " --out '" + out.string() + "' --resume");
  EXPECT_EQ(r.code, 2) << r.err;
  expect_one_line(r.err);
  // The intact one still resumes: the refusals above were the damage's.
  fs::copy_file(pristine, out / "checkpoint.h5", fs::copy_options::overwrite_existing);
  r = run_stresswave(base + " --out '" + out.string() + "' --resume");
  EXPECT_EQ(r.code, 0) << r.err;
}
