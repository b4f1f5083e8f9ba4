// Checkpoints in-process (docs/outputs.md "Checkpoint and restart"): the cadence syntax; a state
// saved at a frame boundary and restored into a fresh simulation of the same scene continues
// bit-identically (point particles and DEM contacts with live tangential histories); only the
// newest two checkpoints are kept; a checkpoint cut short, damaged, or whose frame log does not
// match is detected and the previous one used; a half-written NAME.tmp is never read.
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "io/checkpoint.hpp"
#include "scene/scene.hpp"

namespace fs = std::filesystem;
using namespace riprap;

namespace {

const std::string kPaper = RIPRAP_SOURCE_DIR "/samples/paper-2.00.json";

/// The paper scene reduced to 40 stones dropped as a bag onto the bed in 2.5 m of water, with
/// Hertz-Mindlin contacts: they land on each other and pile up (tens of live contacts).
std::vector<std::string> dem_overrides() {
  return {"contact.model=hertz_mindlin",
          R"(stones.gradation.table=[{"diameter":0.3,"count":30},{"diameter":0.5,"count":10}])",
          "water.depth=2.5",
          "release.position=[2,5,1.6]",
          "current.mean_speed=0.5",
          "time.end=2.5"};
}

struct Sim {
  scene::Scene sc;
  std::unique_ptr<coupling::Simulation> sim;
};

Sim make_sim(const std::vector<std::string>& overrides) {
  Sim s;
  s.sc = scene::load_scene_file(kPaper, overrides);
  const auto stones = scene::make_stones(s.sc);
  s.sim = std::make_unique<coupling::Simulation>(scene::make_one_way_model(s.sc), stones,
                                                 scene::make_run_controls(s.sc),
                                                 scene::make_contact_setup(s.sc, stones.size()));
  return s;
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

bool same_frame(const coupling::Frame& a, const coupling::Frame& b) {
  return std::memcmp(&a.time, &b.time, sizeof a.time) == 0 && same_bits(a.x, b.x) &&
         same_bits(a.v, b.v) && same_bits(a.omega, b.omega) &&
         same_bits(a.fluid_force, b.fluid_force) && same_bits(a.contact_force, b.contact_force) &&
         a.status == b.status;
}

std::string state_of(const coupling::Simulation& sim) {
  ArchiveWriter ar;
  sim.save_state(ar);
  return ar.bytes();
}

/// Runs `frames` frames, saves, restores into a fresh simulation, runs both to the end and
/// compares every frame and the final state bit for bit.
void check_round_trip(const std::vector<std::string>& overrides, int frames) {
  Sim a = make_sim(overrides);
  for (int k = 0; k < frames; ++k) a.sim->advance_frame();
  ASSERT_FALSE(a.sim->finished()) << "the checkpoint must be taken mid-run";
  const std::string saved = state_of(*a.sim);
  Sim b = make_sim(overrides);
  ArchiveReader ar(saved);
  b.sim->restore_state(ar, a.sim->frames());
  EXPECT_TRUE(ar.at_end());
  EXPECT_EQ(state_of(*b.sim), saved) << "restore then save must give the bytes that were saved";
  while (!a.sim->finished()) a.sim->advance_frame();
  while (!b.sim->finished()) b.sim->advance_frame();
  ASSERT_EQ(a.sim->frames().size(), b.sim->frames().size());
  for (std::size_t k = 0; k < a.sim->frames().size(); ++k)
    ASSERT_TRUE(same_frame(a.sim->frames()[k], b.sim->frames()[k])) << "frame " << k;
  EXPECT_EQ(state_of(*a.sim), state_of(*b.sim));
  EXPECT_EQ(a.sim->steps(), b.sim->steps());
}

std::string bytes_of(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

void write_bytes(const fs::path& p, const std::string& b) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << b;
}

fs::path scratch(const std::string& tag) {
  const fs::path d =
      fs::temp_directory_path() / ("riprap_ckpt_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(CheckpointCadence, ParsesWallClockAndFrameCounts) {
  EXPECT_EQ(io::parse_checkpoint_every("5s").wall_seconds, 5.0);
  EXPECT_EQ(io::parse_checkpoint_every("2.5min").wall_seconds, 150.0);
  EXPECT_EQ(io::parse_checkpoint_every("1h").wall_seconds, 3600.0);
  EXPECT_EQ(io::parse_checkpoint_every("0s").wall_seconds, 0.0);
  EXPECT_EQ(io::parse_checkpoint_every("20frames").frames, 20);
  EXPECT_EQ(io::parse_checkpoint_every("1frame").frames, 1);
  EXPECT_LT(io::parse_checkpoint_every("20frames").wall_seconds, 0.0);
  for (const char* bad : {"5", "", "abc", "-1s", "5 parsecs", "0frames", "1.5frames"}) {
    try {
      io::parse_checkpoint_every(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_EQ(e.pointer(), "--checkpoint-every") << bad;
      EXPECT_EQ(e.value(), bad);
    }
  }
}

TEST(CheckpointState, PointParticlesContinueBitIdentical) {
  check_round_trip({"contact.model=none", "time.relaxation_fraction=0.01"}, 30);
}

TEST(CheckpointState, DemWithContactHistoriesContinuesBitIdentical) {
  // At frame 30 (t = 1.5 s) the group is on the bed and most stones touch each other.
  Sim probe = make_sim(dem_overrides());
  for (int k = 0; k < 30; ++k) probe.sim->advance_frame();
  std::size_t touching = 0;
  for (const Vec3& f : probe.sim->frames().back().contact_force) touching += f.norm() > 0.0;
  ASSERT_GT(touching, 20u) << "the checkpoint should fall while stones are in contact";
  check_round_trip(dem_overrides(), 30);
}

namespace {

/// The bytes of `saved` with the version that follows the tag `tag` set to `version`.
std::string with_version(std::string saved, const std::string& tag, std::uint32_t version) {
  const std::size_t at = saved.find(tag);
  EXPECT_NE(at, std::string::npos) << tag;
  if (at != std::string::npos)
    std::memcpy(saved.data() + at + tag.size(), &version, sizeof version);
  return saved;
}

}  // namespace

// A checkpoint of an older layout is refused by name, never misread: the simulation's own tag
// (coupling::OneWaySimulation v2 before the rename) and the DEM state (v4 before the landing
// velocity).
TEST(CheckpointState, OlderLayoutsAreRefusedByName) {
  Sim a = make_sim(dem_overrides());
  a.sim->advance_frame();
  const std::string saved = state_of(*a.sim);
  const auto refused = [&](const std::string& bytes, const std::string& expected) {
    Sim b = make_sim(dem_overrides());
    ArchiveReader ar(bytes);
    try {
      b.sim->restore_state(ar, a.sim->frames());
      ADD_FAILURE() << "accepted a checkpoint of an older layout (" << expected << ")";
    } catch (const CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  ArchiveWriter old;
  old.begin("coupling::OneWaySimulation", 2);
  const std::size_t head =
      sizeof(std::uint64_t) + std::string("coupling::Simulation").size() + sizeof(std::uint32_t);
  refused(old.bytes() + saved.substr(head),
          "expected coupling::Simulation v3, found coupling::OneWaySimulation v2");
  refused(with_version(saved, "dem::DemState", 5),
          "expected dem::DemState v6, found dem::DemState v5");
}

TEST(CheckpointState, RestoreRefusesAnotherScene) {
  Sim a = make_sim(dem_overrides());
  a.sim->advance_frame();
  const std::string saved = state_of(*a.sim);
  Sim point = make_sim({"contact.model=none"});  // 277 stones, no contacts
  ArchiveReader ar(saved);
  EXPECT_THROW(point.sim->restore_state(ar, a.sim->frames()), CheckpointError);
}

TEST(CheckpointFiles, KeepsTwoAndFallsBackWhenTheNewestIsCutShortOrDamaged) {
  const fs::path dir = scratch("files");
  Sim s = make_sim(dem_overrides());
  std::vector<std::string> states;
  {
    io::Checkpointer ck(dir, io::parse_checkpoint_every("1frame"));
    for (int k = 0; k < 3; ++k) {
      s.sim->advance_frame();
      EXPECT_TRUE(ck.due(s.sim->frames().size()));
      ck.write(s.sc, s.sim->view(), {1.0, 2.0, 3.0}, 0.5);
      EXPECT_FALSE(ck.due(s.sim->frames().size()));
      states.push_back(state_of(*s.sim));
    }
  }
  const fs::path folder = dir / "checkpoint";
  EXPECT_FALSE(fs::exists(folder / "checkpoint_000001.rrck"));
  ASSERT_TRUE(fs::exists(folder / "checkpoint_000002.rrck"));
  const fs::path newest = folder / "checkpoint_000003.rrck";
  ASSERT_TRUE(fs::exists(newest));
  {
    const io::LoadedCheckpoint c = io::load_checkpoint(dir);
    EXPECT_EQ(c.sequence, 3u);
    EXPECT_EQ(c.state, states[2]);
    EXPECT_EQ(c.frames.size(), 4u);  // the initial frame and three more
    EXPECT_TRUE(same_frame(c.frames.back(), s.sim->frames().back()));
    EXPECT_EQ(c.scene_json, s.sc.resolved_json);
    EXPECT_EQ(c.wall.output, 3.0);
    EXPECT_EQ(c.checkpoint_wall, 0.5);
    EXPECT_EQ(c.cadence, "1frame");
    EXPECT_TRUE(c.rejected.empty());
  }
  const std::string good = bytes_of(newest);
  // Cut short anywhere (by one byte, in the footer, in the middle), or one bit flipped inside:
  // the newest is rejected and the previous one is used.
  for (std::size_t cut : {good.size() - 1, good.size() - 10, good.size() / 2, std::size_t{5}}) {
    write_bytes(newest, good.substr(0, cut));
    const io::LoadedCheckpoint c = io::load_checkpoint(dir);
    EXPECT_EQ(c.sequence, 2u) << "cut at " << cut;
    EXPECT_EQ(c.state, states[1]);
    EXPECT_EQ(c.frames.size(), 3u);
    ASSERT_EQ(c.rejected.size(), 1u);
    EXPECT_NE(c.rejected[0].find("checkpoint_000003"), std::string::npos) << c.rejected[0];
  }
  std::string flipped = good;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x10);
  write_bytes(newest, flipped);
  EXPECT_EQ(io::load_checkpoint(dir).sequence, 2u);
  // A frame log damaged inside the part the newest lists but not the previous: previous used.
  write_bytes(newest, good);
  const fs::path log = folder / "frames.rrfl";
  const std::string log_good = bytes_of(log);
  std::string log_bad = log_good;
  log_bad[log_bad.size() - 3] = static_cast<char>(log_bad[log_bad.size() - 3] ^ 1);
  write_bytes(log, log_bad);
  EXPECT_EQ(io::load_checkpoint(dir).sequence, 2u);
  // A log cut short (the kill came mid-append after the newest) with both checkpoints intact.
  write_bytes(log, log_good + "partial frame");
  EXPECT_EQ(io::load_checkpoint(dir).sequence, 3u);
  // A half-written checkpoint under its temporary name is never read, even if newer.
  write_bytes(folder / "checkpoint_000004.rrck.tmp", good.substr(0, 100));
  EXPECT_EQ(io::load_checkpoint(dir).sequence, 3u);
  // Nothing usable: a clear error listing why each was rejected.
  write_bytes(newest, good.substr(0, 10));
  write_bytes(folder / "checkpoint_000002.rrck", "");
  try {
    io::load_checkpoint(dir);
    ADD_FAILURE() << "no usable checkpoint, yet one was loaded";
  } catch (const CheckpointError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no usable checkpoint"), std::string::npos) << m;
    EXPECT_NE(m.find("checkpoint_000002"), std::string::npos) << m;
    EXPECT_NE(m.find("checkpoint_000003"), std::string::npos) << m;
  }
  fs::remove_all(dir);
}

TEST(CheckpointFiles, ResumedCheckpointerCutsTheLogBackAndContinuesTheSequence) {
  const fs::path dir = scratch("resume");
  Sim s = make_sim({"contact.model=none", "time.relaxation_fraction=0.01"});
  {
    io::Checkpointer ck(dir, io::parse_checkpoint_every("2frames"));
    for (int k = 0; k < 4; ++k) {
      s.sim->advance_frame();
      if (ck.due(s.sim->frames().size())) ck.write(s.sc, s.sim->view(), {}, 0.0);
    }
  }
  const fs::path log = dir / "checkpoint" / "frames.rrfl";
  const auto log_size = fs::file_size(log);
  write_bytes(log, bytes_of(log) + "junk of a kill mid-append");
  const io::LoadedCheckpoint from = io::load_checkpoint(dir);
  EXPECT_EQ(from.sequence, 2u);  // after frames 2 and 4 (of 0..4)
  {
    io::Checkpointer ck(dir, io::parse_checkpoint_every("2frames"), from);
    EXPECT_EQ(fs::file_size(log), log_size);
    EXPECT_FALSE(ck.due(s.sim->frames().size()));
    s.sim->advance_frame();
    s.sim->advance_frame();
    ASSERT_TRUE(ck.due(s.sim->frames().size()));
    EXPECT_EQ(ck.write(s.sc, s.sim->view(), {}, 0.0).filename(), "checkpoint_000003.rrck");
  }
  const io::LoadedCheckpoint c = io::load_checkpoint(dir);
  EXPECT_EQ(c.sequence, 3u);
  ASSERT_EQ(c.frames.size(), s.sim->frames().size());
  for (std::size_t k = 0; k < c.frames.size(); ++k)
    EXPECT_TRUE(same_frame(c.frames[k], s.sim->frames()[k])) << k;
  fs::remove_all(dir);
}

TEST(CheckpointFiles, WallClockCadenceIsDueOnlyAfterItsInterval) {
  const fs::path dir = scratch("wall");
  {
    io::Checkpointer every(dir, io::parse_checkpoint_every("0s"));
    EXPECT_TRUE(every.due(1));
  }
  {
    io::Checkpointer hourly(dir, io::parse_checkpoint_every("1h"));
    EXPECT_FALSE(hourly.due(1000000));
  }
  fs::remove_all(dir);
}
