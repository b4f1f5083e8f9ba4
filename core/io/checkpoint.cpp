#include "io/checkpoint.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

#include "common/archive.hpp"
#include "common/error.hpp"
#include "common/timer.hpp"
#include "fluid/solver_state.hpp"

namespace riprap::io {

namespace fs = std::filesystem;

namespace {

constexpr char kStateMagic[8] = {'R', 'I', 'P', 'R', 'A', 'P', 'C', 'K'};
constexpr char kFooterMagic[8] = {'R', 'R', 'C', 'K', '-', 'E', 'N', 'D'};
constexpr char kLogMagic[8] = {'R', 'I', 'P', 'R', 'A', 'P', 'F', 'L'};
constexpr std::uint32_t kFormatVersion = 1;
constexpr std::uint32_t kByteOrderMark = 0x01020304u;  // reads 04 03 02 01 on little-endian
constexpr std::size_t kHeaderBytes = 16;               // magic, format version, byte-order mark
constexpr std::size_t kFooterBytes = 24;               // magic, u64 length, u32 crc, u32 zero
constexpr const char* kLogName = "frames.rrfl";

std::string sys_error(const std::string& what, const fs::path& p) {
  return what + " " + p.string() + ": " + std::strerror(errno);
}

void write_all(int fd, const char* data, std::size_t n, const fs::path& p) {
  while (n > 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) throw std::runtime_error(sys_error("cannot write", p));
    data += w;
    n -= static_cast<std::size_t>(w);
  }
}

void fsync_path(const fs::path& p, bool directory) {
  const int fd = ::open(p.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) throw std::runtime_error(sys_error("cannot open", p));
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw std::runtime_error(sys_error("cannot fsync", p));
}

std::string header_bytes(const char (&magic)[8]) {
  ArchiveWriter ar;
  ar.raw(magic, sizeof magic);
  ar.put(kFormatVersion);
  ar.put(kByteOrderMark);
  return ar.bytes();
}

void check_header(std::string_view bytes, const char (&magic)[8], const fs::path& p) {
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), magic, sizeof magic) != 0)
    throw CheckpointError(p.string() + ": not a riprap checkpoint file");
  ArchiveReader ar(bytes.substr(8, 8));
  const auto version = ar.get<std::uint32_t>();
  const auto bom = ar.get<std::uint32_t>();
  if (bom != kByteOrderMark)
    throw CheckpointError(p.string() + ": written on a machine of the other byte order");
  if (version != kFormatVersion)
    throw CheckpointError(p.string() + ": checkpoint format " + std::to_string(version) +
                          ", this riprap reads format " + std::to_string(kFormatVersion));
}

std::string read_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw CheckpointError("cannot read " + p.string());
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string checkpoint_name(std::uint64_t seq) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "checkpoint_%06llu.rrck", static_cast<unsigned long long>(seq));
  return buf;
}

/// Checkpoint files of a folder, newest first.
std::vector<std::pair<std::uint64_t, fs::path>> list_checkpoints(const fs::path& folder) {
  std::vector<std::pair<std::uint64_t, fs::path>> out;
  if (!fs::is_directory(folder)) return out;
  const std::regex name(R"(checkpoint_([0-9]{6,})\.rrck)");
  for (const auto& e : fs::directory_iterator(folder)) {
    std::smatch m;
    const std::string f = e.path().filename().string();
    if (std::regex_match(f, m, name)) out.emplace_back(std::stoull(m[1].str()), e.path());
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  return out;
}

/// Reads and checks one state file (footer, header, layout); frames are not loaded here.
LoadedCheckpoint read_state_file(const fs::path& p) {
  const std::string bytes = read_file(p);
  if (bytes.size() < kHeaderBytes + kFooterBytes)
    throw CheckpointError(p.string() + ": cut short (" + std::to_string(bytes.size()) + " bytes)");
  const std::string_view all(bytes);
  const std::string_view foot = all.substr(bytes.size() - kFooterBytes);
  ArchiveReader fr(foot.substr(8));
  const auto length = fr.get<std::uint64_t>();
  const auto crc = fr.get<std::uint32_t>();
  if (std::memcmp(foot.data(), kFooterMagic, sizeof kFooterMagic) != 0 ||
      length != bytes.size() - kFooterBytes)
    throw CheckpointError(p.string() + ": cut short or damaged (no valid footer)");
  const std::string_view body = all.substr(0, length);
  if (crc32(body.data(), body.size()) != crc)
    throw CheckpointError(p.string() + ": damaged (CRC-32 mismatch)");
  check_header(body, kStateMagic, p);
  ArchiveReader ar(body.substr(kHeaderBytes));
  LoadedCheckpoint c;
  c.file = p;
  ar.begin("io::CheckpointRun", 2);
  ar.get(c.sequence);
  ar.get(c.version);
  ar.get(c.scene_json);
  ar.get(c.cadence);
  ar.get(c.wall.total);
  ar.get(c.wall.simulation);
  ar.get(c.wall.output);
  ar.get(c.checkpoint_wall);
  const auto nf = ar.get<std::uint64_t>();
  ar.get(c.log_bytes);
  ar.get(c.log_crc);
  c.has_flow = ar.get<std::uint8_t>() != 0;
  ar.get(c.state);
  if (!ar.at_end()) throw CheckpointError(p.string() + ": trailing bytes after the state");
  c.frames.resize(static_cast<std::size_t>(std::min<std::uint64_t>(nf, c.log_bytes)));
  return c;
}

/// Reads the frames the checkpoint lists from the frame log and checks its CRC.
void read_frames(const fs::path& log, LoadedCheckpoint& c) {
  const std::string bytes = read_file(log);
  if (bytes.size() < c.log_bytes)
    throw CheckpointError(log.string() + ": shorter (" + std::to_string(bytes.size()) +
                          " bytes) than checkpoint " + c.file.filename().string() + " recorded (" +
                          std::to_string(c.log_bytes) + ")");
  const std::string_view used = std::string_view(bytes).substr(0, c.log_bytes);
  if (crc32(used.data(), used.size()) != c.log_crc)
    throw CheckpointError(log.string() + ": does not match checkpoint " +
                          c.file.filename().string() + " (CRC-32 mismatch)");
  check_header(used, kLogMagic, log);
  ArchiveReader ar(used.substr(kHeaderBytes));
  if (c.has_flow) c.flow.resize(c.frames.size());
  for (std::size_t k = 0; k < c.frames.size(); ++k) {
    coupling::restore(ar, c.frames[k]);
    if (c.has_flow) restore(ar, c.flow[k]);
  }
  if (!ar.at_end())
    throw CheckpointError(log.string() + ": holds more than the " +
                          std::to_string(c.frames.size()) + " frames of " +
                          c.file.filename().string());
}

}  // namespace

CheckpointCadence parse_checkpoint_every(const std::string& text) {
  const std::regex form(R"(\s*([0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\s*(s|min|h|frames?)\s*)");
  std::smatch m;
  const char* allowed =
      "a wall-clock interval (\"5s\", \"2.5min\", \"1h\"; \"0s\" = every frame) or a count of "
      "frames (\"20frames\")";
  if (!std::regex_match(text, m, form)) throw InputError("--checkpoint-every", text, allowed);
  const double v = std::stod(m[1].str());
  const std::string unit = m[2].str();
  CheckpointCadence c;
  c.text = text;
  if (unit.rfind("frame", 0) == 0) {
    if (!(v >= 1.0) || v != std::floor(v) || v > 1e12)
      throw InputError("--checkpoint-every", text, "a whole number of frames >= 1");
    c.frames = static_cast<std::int64_t>(v);
  } else {
    if (!std::isfinite(v)) throw InputError("--checkpoint-every", text, allowed);
    c.wall_seconds = v * (unit == "min" ? 60.0 : unit == "h" ? 3600.0 : 1.0);
  }
  return c;
}

bool has_checkpoint(const fs::path& dir) {
  return !list_checkpoints(dir / "checkpoint").empty();
}

LoadedCheckpoint load_checkpoint(const fs::path& dir) {
  const fs::path folder = dir / "checkpoint";
  std::vector<std::string> rejected;
  for (const auto& [seq, path] : list_checkpoints(folder)) {
    try {
      LoadedCheckpoint c = read_state_file(path);
      if (c.sequence != seq)
        throw CheckpointError(path.string() + ": holds sequence " + std::to_string(c.sequence));
      read_frames(folder / kLogName, c);
      c.rejected = rejected;
      return c;
    } catch (const CheckpointError& e) {
      rejected.push_back(e.what());
    }
  }
  std::string why = "no usable checkpoint in " + folder.string();
  for (const auto& r : rejected) why += "\n  " + r;
  throw CheckpointError(why);
}

Checkpointer::Checkpointer(const fs::path& dir, CheckpointCadence cadence)
    : folder_(dir / "checkpoint"), cadence_(std::move(cadence)) {
  fs::remove_all(folder_);
  fs::create_directories(folder_);
  const fs::path log = folder_ / kLogName;
  log_fd_ = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd_ < 0) throw std::runtime_error(sys_error("cannot create", log));
  const std::string head = header_bytes(kLogMagic);
  write_all(log_fd_, head.data(), head.size(), log);
  log_bytes_ = head.size();
  log_crc_ = crc32(head.data(), head.size());
  last_wall_ = wall_seconds();
}

Checkpointer::Checkpointer(const fs::path& dir, CheckpointCadence cadence,
                           const LoadedCheckpoint& from)
    : folder_(dir / "checkpoint"), cadence_(std::move(cadence)) {
  const fs::path log = folder_ / kLogName;
  log_fd_ = ::open(log.c_str(), O_WRONLY | O_CLOEXEC);
  if (log_fd_ < 0) throw std::runtime_error(sys_error("cannot open", log));
  if (::ftruncate(log_fd_, static_cast<off_t>(from.log_bytes)) != 0 ||
      ::lseek(log_fd_, 0, SEEK_END) != static_cast<off_t>(from.log_bytes))
    throw std::runtime_error(sys_error("cannot cut back", log));
  log_bytes_ = from.log_bytes;
  log_crc_ = from.log_crc;
  logged_frames_ = last_frames_ = from.frames.size();
  has_flow_ = from.frames.empty() ? -1 : int(from.has_flow);
  sequence_ = from.sequence;
  // Newer checkpoints than the one resumed from are unusable (it was chosen as the newest
  // usable): remove them so that they cannot shadow the ones this segment writes.
  for (const auto& [seq, path] : list_checkpoints(folder_))
    if (seq > sequence_) fs::remove(path);
  last_wall_ = wall_seconds();
}

Checkpointer::~Checkpointer() {
  if (log_fd_ >= 0) ::close(log_fd_);
}

bool Checkpointer::due(std::size_t frames) const {
  if (cadence_.frames > 0)
    return frames >= last_frames_ + static_cast<std::size_t>(cadence_.frames);
  return cadence_.wall_seconds >= 0.0 && wall_seconds() - last_wall_ >= cadence_.wall_seconds;
}

void Checkpointer::log_frames(const coupling::RunView& view, const FlowFrameSource& flow) {
  const std::vector<coupling::Frame>& frames = view.frames();
  if (logged_frames_ >= frames.size()) return;
  if (has_flow_ >= 0 && has_flow_ != int(bool(flow)))
    throw std::logic_error("Checkpointer: flow planes given for some frames only");
  has_flow_ = bool(flow);
  ArchiveWriter ar;
  for (std::size_t k = logged_frames_; k < frames.size(); ++k) {
    coupling::save(ar, frames[k]);
    if (!flow) continue;
    const fluid::FlowSnapshot* s = flow(k);
    if (s == nullptr)
      throw std::logic_error("Checkpointer: no flow snapshot for frame " + std::to_string(k) +
                             " (log each frame before the run drops its snapshot)");
    save(ar, flow_frame_planes(frames[k], *s));
  }
  const std::string& b = ar.bytes();
  const fs::path log = folder_ / kLogName;
  write_all(log_fd_, b.data(), b.size(), log);
  log_bytes_ += b.size();
  log_crc_ = crc32(b.data(), b.size(), log_crc_);
  logged_frames_ = frames.size();
}

fs::path Checkpointer::write(const scene::Scene& scene, const coupling::RunView& view,
                             const WallTimes& wall, double checkpoint_wall,
                             const FlowFrameSource& flow) {
  log_frames(view, flow);
  const fs::path log = folder_ / kLogName;
  if (::fdatasync(log_fd_) != 0) throw std::runtime_error(sys_error("cannot fsync", log));
  ++sequence_;
  ArchiveWriter ar;
  ar.bytes() = header_bytes(kStateMagic);
  ar.begin("io::CheckpointRun", 2);
  ar.put(sequence_);
  ar.put(std::string(RIPRAP_VERSION));
  ar.put(scene.resolved_json);
  ar.put(cadence_.text);
  ar.put(wall.total);
  ar.put(wall.simulation);
  ar.put(wall.output);
  ar.put(checkpoint_wall);
  ar.put(static_cast<std::uint64_t>(view.frames().size()));
  ar.put(log_bytes_);
  ar.put(log_crc_);
  ar.put(static_cast<std::uint8_t>(has_flow_ == 1));
  ArchiveWriter state;
  view.save_state(state);
  ar.put(state.bytes());
  const auto length = static_cast<std::uint64_t>(ar.bytes().size());
  const std::uint32_t crc = crc32(ar.bytes().data(), ar.bytes().size());
  ar.raw(kFooterMagic, sizeof kFooterMagic);
  ar.put(length);
  ar.put(crc);
  ar.put(std::uint32_t{0});

  const fs::path final_path = folder_ / checkpoint_name(sequence_);
  const fs::path tmp = final_path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(sys_error("cannot create", tmp));
  try {
    write_all(fd, ar.bytes().data(), ar.bytes().size(), tmp);
    if (::fsync(fd) != 0) throw std::runtime_error(sys_error("cannot fsync", tmp));
  } catch (...) {
    ::close(fd);
    fs::remove(tmp);
    throw;
  }
  ::close(fd);
  fs::rename(tmp, final_path);
  fsync_path(folder_, true);
  // Keep the newest two: if this one turns out unreadable, the previous one still is.
  for (const auto& [seq, path] : list_checkpoints(folder_))
    if (seq + 1 < sequence_) fs::remove(path);
  last_wall_ = wall_seconds();
  last_frames_ = view.frames().size();
  return final_path;
}

void Checkpointer::remove() {
  if (log_fd_ >= 0) ::close(log_fd_);
  log_fd_ = -1;
  fs::remove_all(folder_);
}

FolderLock::FolderLock(const fs::path& dir) {
  const fs::path p = dir / ".riprap.lock";
  fd_ = ::open(p.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(sys_error("cannot create", p));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(
        "--out", dir.string(),
        "a folder no other riprap run is writing (another run or resume holds " + p.string() + ")");
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace riprap::io
