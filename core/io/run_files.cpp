#include "io/run_files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <regex>
#include <span>
#include <stdexcept>

#include "io/flow_files.hpp"

namespace riprap::io {

namespace fs = std::filesystem;

namespace {

/// Removes what an earlier run wrote into dir (its frames could outnumber this run's, and its
/// results.h5 would pass for this run's if this one failed). Touches only riprap's own names.
void remove_previous_outputs(const fs::path& dir) {
  std::error_code ec;
  fs::remove(dir / "results.h5", ec);
  const fs::path vtk = dir / "vtk";
  if (!fs::is_directory(vtk)) return;
  const std::regex ours(
      R"(stones_[0-9]{6}\.vtp|stones\.pvd|bed\.vtp|flow_[0-9]{6}\.vti|flow\.pvd|.*\.tmp)");
  std::vector<fs::path> old;
  for (const auto& e : fs::directory_iterator(vtk))
    if (std::regex_match(e.path().filename().string(), ours)) old.push_back(e.path());
  for (const auto& p : old) fs::remove(p, ec);
}

/// Resume: removes what the interrupted run wrote after its checkpoint (frames from index
/// `keep` on, the .pvd and bed, temporaries, a results.h5 that never got its final name).
void remove_after_checkpoint(const fs::path& dir, std::size_t keep) {
  std::error_code ec;
  fs::remove(dir / "results.h5", ec);
  fs::remove(dir / "results.h5.tmp", ec);
  const fs::path vtk = dir / "vtk";
  if (!fs::is_directory(vtk)) return;
  const std::regex frame(R"((?:stones_|flow_)([0-9]{6,})\.(?:vtp|vti))");
  const std::regex other(R"(stones\.pvd|flow\.pvd|bed\.vtp|.*\.tmp)");
  std::vector<fs::path> old;
  for (const auto& e : fs::directory_iterator(vtk)) {
    const std::string f = e.path().filename().string();
    std::smatch m;
    if ((std::regex_match(f, m, frame) && std::stoull(m[1].str()) >= keep) ||
        std::regex_match(f, other))
      old.push_back(e.path());
  }
  for (const auto& p : old) fs::remove(p, ec);
}

}  // namespace

RunFileWriter::RunFileWriter(const fs::path& dir, const scene::Scene& scene,
                             const coupling::RunView& view, Start start, FlowFrameSource flow,
                             const std::vector<FlowFramePlanes>* restored)
    : dir_(dir), scene_(scene), view_(view), flow_(std::move(flow)) {
  const auto& frames = view_.frames();
  if (start == Start::resume && flow_ && (restored == nullptr || restored->size() != frames.size()))
    throw std::logic_error("RunFileWriter: a resumed two-way run needs the planes of its " +
                           std::to_string(frames.size()) + " restored frames");
  fs::create_directories(dir_);
  if (start == Start::fresh) {
    remove_previous_outputs(dir_);
  } else {
    remove_after_checkpoint(dir_, frames.size());
  }
  if (scene_.output.vtk) fs::create_directories(dir_ / "vtk");
  if (scene_.output.hdf5)
    h5_ = std::make_unique<ResultsFile>(dir_ / "results.h5", scene_, view_.particles().size());
  if (start == Start::resume) {
    // The frames up to the checkpoint were on disk before it was taken (each under its final
    // name only when complete; the stone frames not fsync'ed: after a power loss one may be
    // empty, and it is written again from the frame log; the flow frames were fsync'ed before
    // the checkpoint, and the log keeps only their planes).
    for (std::size_t k = 0; scene_.output.vtk && k < frames.size(); ++k) {
      const std::string name = stones_frame_name(k);
      std::error_code ec;
      if (fs::file_size(dir_ / "vtk" / name, ec) == 0 || ec)
        write_stones_vtp(dir_ / "vtk" / name, view_.particles(), frames[k]);
      pvd_.push_back({frames[k].time, name});
      if (flow_) {
        const std::string fname = flow_frame_name(k);
        if (fs::file_size(dir_ / "vtk" / fname, ec) == 0 || ec) {
          missing_.push_back(fname);
        } else {
          flow_pvd_.push_back({frames[k].time, fname});
        }
      }
    }
    written_ = frames.size();
    if (h5_) {
      h5_->append(std::span(frames), flow_ ? std::span<const FlowFramePlanes>(*restored)
                                           : std::span<const FlowFramePlanes>());
    }
  }
}

const fluid::FlowSnapshot& RunFileWriter::flow(std::size_t k) const {
  const fluid::FlowSnapshot* s = flow_(k);
  if (s == nullptr)
    throw std::logic_error("RunFileWriter: no flow snapshot for frame " + std::to_string(k) +
                           " of " + std::to_string(view_.frames().size()) +
                           " (a two-way run records one per frame and holds it until written)");
  return *s;
}

RunFileWriter::~RunFileWriter() = default;

void RunFileWriter::write_new_frames() {
  const auto& frames = view_.frames();
  if (frames.size() <= written_) return;
  for (std::size_t k = written_; k < frames.size(); ++k) {
    if (scene_.output.vtk) {
      const std::string name = stones_frame_name(k);
      write_stones_vtp(dir_ / "vtk" / name, view_.particles(), frames[k]);
      pvd_.push_back({frames[k].time, name});
    }
    if (!flow_) continue;
    const fluid::FlowSnapshot& s = flow(k);
    if (scene_.output.vtk) {
      const std::string fname = flow_frame_name(k);
      write_flow_vti(dir_ / "vtk" / fname, s);
      flow_pvd_.push_back({frames[k].time, fname});
      unsynced_.push_back(dir_ / "vtk" / fname);
    }
    if (h5_) planes_.push_back(flow_frame_planes(frames[k], s));
  }
  written_ = frames.size();
  // results.h5 in blocks of whole chunks: one extent change per dataset and block, and each
  // chunk compressed once (bench/io, paper-2.00 with contacts, 1538 frames: blocks of 32 frames
  // across chunks of 39 cost 2.3x the one-shot write; frame by frame cost 60 % more).
  const std::size_t block = h5_ ? h5_->frames_per_chunk() : 0;
  if (h5_ && frames.size() - h5_->frames() >= block) {
    const std::size_t whole = (frames.size() - h5_->frames()) / block * block;
    const std::size_t from = h5_->frames();
    const auto planes = std::span<const FlowFramePlanes>(planes_);
    h5_->append(std::span(frames).subspan(from, whole), flow_ ? planes.subspan(0, whole) : planes);
    if (flow_) planes_.erase(planes_.begin(), planes_.begin() + static_cast<std::ptrdiff_t>(whole));
  }
}

void RunFileWriter::sync_flow_files() {
  for (const fs::path& p : unsynced_) {
    const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || ::fsync(fd) != 0) {
      const int e = errno;
      if (fd >= 0) ::close(fd);
      throw std::runtime_error("cannot fsync " + p.string() + ": " + std::strerror(e));
    }
    ::close(fd);
  }
  if (!unsynced_.empty()) {
    const fs::path vtk = dir_ / "vtk";
    const int fd = ::open(vtk.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
      ::fsync(fd);
      ::close(fd);
    }
  }
  unsynced_.clear();
}

std::vector<fs::path> RunFileWriter::finish() {
  write_new_frames();
  std::vector<fs::path> written;
  if (scene_.output.vtk) {
    const fs::path vtk = dir_ / "vtk";
    write_bed_vtp(vtk / "bed.vtp", view_.model().domain, view_.model().bed);
    write_pvd(vtk / "stones.pvd", pvd_);
    written.push_back(vtk / "stones.pvd");
    written.push_back(vtk / "bed.vtp");
    if (flow_ && !flow_pvd_.empty()) {
      write_pvd(vtk / "flow.pvd", flow_pvd_);
      written.push_back(vtk / "flow.pvd");
    }
  }
  if (h5_) {
    const std::size_t from = h5_->frames(), nf = view_.frames().size();
    h5_->append(std::span(view_.frames()).subspan(from), std::span<const FlowFramePlanes>(planes_));
    planes_.clear();
    const bool has_flow = flow_ && nf > 0;
    h5_->finish(scene_, view_, has_flow ? &flow(nf - 1) : nullptr);
    h5_.reset();
    written.push_back(dir_ / "results.h5");
  }
  return written;
}

std::vector<fs::path> write_run_files(const fs::path& dir, const scene::Scene& scene,
                                      const coupling::RunView& view, const FlowFrameSource& flow) {
  RunFileWriter w(dir, scene, view, RunFileWriter::Start::fresh, flow);
  return w.finish();
}

}  // namespace riprap::io
