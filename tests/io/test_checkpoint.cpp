// Checkpoint files: every state field and named value round trip exactly, nothing else is stored, a
// missing value is an incompatibility, and no single flipped byte or truncation gives a checkpoint that
// reads back as valid but different.
#include "io/checkpoint.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <fmt/format.h>

namespace fs = std::filesystem;

namespace wavesph {
namespace {

std::string fresh(const std::string& name) {
  const fs::path d = fs::path(WAVESPH_TEST_OUTPUT) / "checkpoint" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

Particles some_particles(std::size_t n) {
  Particles s;
  for (std::size_t i = 0; i < n; ++i) s.push(i % 3 ? Kind::kFluid : Kind::kWall, 0.1 * i, 0.2 + i, 0.5, 1000 + i);
  // Every field something particular to it, so that a mix-up shows.
  double k = 1;
  s.for_each_field([&](std::string_view, auto& f, unsigned flags) {
    using T = typename std::decay_t<decltype(f)>::value_type;
    if constexpr (std::is_same_v<T, double>) {
      for (std::size_t i = 0; i < f.size(); ++i) f[i] = k + 1.0 / (3.0 + i);
    }
    if (flags & kState) k += 1;
  });
  return s;
}

// The named values of a test: a clock, a flag and an array.
struct Values {
  Clock clock;
  bool flag = false;
  std::vector<double> times;
  void visit(StateVisitor& v) {
    clock.visit_state(v);
    v.value("test/flag", flag);
    v.values("test/times", times);
  }
};

TEST(Checkpoint, StateFieldsAndValuesRoundTripExactly) {
  const std::string dir = fresh("round_trip");
  const Particles s = some_particles(37);
  Values in;
  in.clock = {.t = 1.0 / 3.0,
              .step = 12345678901ull,
              .dt = 1e-5 / 7,
              .dt_next = 2e-5 / 7,
              .n_lost = 3,
              .n_overtopped = 5,
              .overtopped_volume = 0.1 / 9};
  in.flag = true;
  in.times = {0.5, 1.0 / 7.0};
  const std::string path = write_checkpoint(
      dir, 42, s, "name = \"x\"\n", [&](StateVisitor& v) { in.visit(v); }, 2);
  EXPECT_EQ(fs::path(path).filename(), "checkpoint_000000000042.h5");
  Checkpoint c = Checkpoint::read(path);
  EXPECT_EQ(c.case_text(), "name = \"x\"\n");
  Values out;
  c.restore([&](StateVisitor& v) { out.visit(v); });
  EXPECT_EQ(out.clock.t, in.clock.t);
  EXPECT_EQ(out.clock.step, in.clock.step);
  EXPECT_EQ(out.clock.dt, in.clock.dt);
  EXPECT_EQ(out.clock.dt_next, in.clock.dt_next);
  EXPECT_EQ(out.clock.n_lost, in.clock.n_lost);
  EXPECT_EQ(out.clock.n_overtopped, in.clock.n_overtopped);
  EXPECT_EQ(out.clock.overtopped_volume, in.clock.overtopped_volume);
  EXPECT_TRUE(out.flag);
  EXPECT_EQ(out.times, in.times);
  const Particles& r = c.particles();
  ASSERT_EQ(r.size(), s.size());
  // State fields equal; scratch fields sized but not stored (zero).
  const auto check = [&](std::string_view name, const auto& f, unsigned flags) {
    r.for_each_field([&](std::string_view n2, const auto& g, unsigned) {
      if constexpr (std::is_same_v<std::decay_t<decltype(f)>, std::decay_t<decltype(g)>>) {
        if (n2 != name) return;
        ASSERT_EQ(g.size(), f.size()) << name;
        if (flags & kState) {
          EXPECT_EQ(g, f) << name;
        } else {
          for (const auto& x : g) EXPECT_EQ(x, std::decay_t<decltype(x)>{}) << name;
        }
      }
    });
  };
  s.for_each_field(check);
}

TEST(Checkpoint, AMissingValueIsAnIncompatibility) {
  const std::string dir = fresh("missing");
  Values in;
  const std::string path = write_checkpoint(
      dir, 1, some_particles(3), "", [&](StateVisitor& v) { in.clock.visit_state(v); }, 2);
  const Checkpoint c = Checkpoint::read(path);
  Values out;
  try {
    c.restore([&](StateVisitor& v) { out.visit(v); });
    ADD_FAILURE() << "restored a value the checkpoint lacks";
  } catch (const CheckpointError& e) {
    EXPECT_TRUE(e.incompatible);
    EXPECT_NE(std::string(e.what()).find("no value 'test/flag'"), std::string::npos) << e.what();
  }
}

TEST(Checkpoint, AnotherBuildIsRefusedAsIncompatible) {
  const std::string dir = fresh("other_build");
  Values v;
  write_checkpoint(
      dir, 3, some_particles(2), "", [&](StateVisitor& sv) { v.visit(sv); }, 2,
      CheckpointIdentity{.build = "0123abc Debug"});
  try {
    newest_valid_checkpoint(dir, [](const std::string& w) { ADD_FAILURE() << "warned: " << w; });
    ADD_FAILURE() << "a checkpoint of another build was taken";
  } catch (const CheckpointError& e) {
    EXPECT_TRUE(e.incompatible);
    EXPECT_NE(std::string(e.what()).find("written by build '0123abc Debug'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(list_checkpoints(dir).size(), 1u);  // not set aside: it is not damaged
}

TEST(Checkpoint, AnotherBuildIsTakenWhenAnyBuildIsAccepted) {
  const std::string dir = fresh("any_build");
  Values in;
  in.clock.t = 0.25;
  in.times = {1.0 / 7.0};
  write_checkpoint(
      dir, 3, some_particles(5), "", [&](StateVisitor& sv) { in.visit(sv); }, 2,
      CheckpointIdentity{.build = "0123abc Debug"});
  const Checkpoint c = newest_valid_checkpoint(
      dir, [](const std::string& w) { ADD_FAILURE() << "warned: " << w; }, BuildCheck::kAny);
  EXPECT_EQ(c.build(), "0123abc Debug");
  Values out;
  c.restore([&](StateVisitor& v) { out.visit(v); });
  EXPECT_EQ(out.clock.t, in.clock.t);
  EXPECT_EQ(out.times, in.times);
  // This build's own checkpoint, newer: what the default check takes.
  const std::string own = write_checkpoint(
      dir, 4, some_particles(5), "", [&](StateVisitor& sv) { in.visit(sv); }, 2);
  const Checkpoint newest =
      newest_valid_checkpoint(dir, [](const std::string& w) { ADD_FAILURE() << "warned: " << w; });
  EXPECT_EQ(newest.path(), own);
  EXPECT_EQ(newest.build(), build_id());
}

TEST(Checkpoint, AnotherBuildsLayoutIsRefusedNotSetAsideAsDamaged) {
  // Another build that has one particle field fewer but the same format number: taken with kAny, its
  // checkpoint is whole (it passes the file's check) and lacks a dataset — an incompatibility, so it is
  // neither taken nor renamed *.damaged.
  const std::string dir = fresh("other_layout");
  Values v;
  write_checkpoint(
      dir, 3, some_particles(2), "", [&](StateVisitor& sv) { v.visit(sv); }, 2,
      CheckpointIdentity{.build = "0123abc Debug", .omit_field = "vx"});
  try {
    newest_valid_checkpoint(
        dir, [](const std::string& w) { ADD_FAILURE() << "warned: " << w; }, BuildCheck::kAny);
    ADD_FAILURE() << "a checkpoint without particles/vx was taken";
  } catch (const CheckpointError& e) {
    EXPECT_TRUE(e.incompatible) << e.what();
    EXPECT_NE(std::string(e.what()).find("no dataset 'particles/vx'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(list_checkpoints(dir).size(), 1u);
}

TEST(Checkpoint, AnotherFormatIsRefusedAsIncompatible) {
  const std::string dir = fresh("other_format");
  Values v;
  write_checkpoint(
      dir, 3, some_particles(2), "", [&](StateVisitor& sv) { v.visit(sv); }, 2,
      CheckpointIdentity{.format = kCheckpointFormat + 1});
  try {
    // Not even when any build is accepted: another format is another layout.
    newest_valid_checkpoint(
        dir, [](const std::string& w) { ADD_FAILURE() << "warned: " << w; }, BuildCheck::kAny);
    ADD_FAILURE() << "a checkpoint of another format was taken";
  } catch (const CheckpointError& e) {
    EXPECT_TRUE(e.incompatible);
    EXPECT_NE(std::string(e.what()).find(
                  fmt::format("format {} (this build reads format {})", kCheckpointFormat + 1, kCheckpointFormat)),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(list_checkpoints(dir).size(), 1u);  // not set aside: it is not damaged
}

TEST(Checkpoint, KeepsTheNewestAndLeavesNoTemporaryFile) {
  const std::string dir = fresh("keep");
  Values v;
  for (std::uint64_t step : {5, 10, 15, 20}) {
    write_checkpoint(
        dir, step, some_particles(2), "", [&](StateVisitor& sv) { v.visit(sv); }, 2);
  }
  const std::vector<std::string> all = list_checkpoints(dir);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(fs::path(all[0]).filename(), "checkpoint_000000000020.h5");
  EXPECT_EQ(fs::path(all[1]).filename(), "checkpoint_000000000015.h5");
  EXPECT_EQ(std::distance(fs::directory_iterator(fs::path(dir) / "checkpoints"), fs::directory_iterator()), 2);
}

TEST(Checkpoint, NoFlippedByteOrTruncationReadsBackAsADifferentValidCheckpoint) {
  const std::string dir = fresh("flips");
  const Particles s = some_particles(20);
  Values in;
  in.clock.t = 0.25;
  in.times = {1, 2, 3};
  const std::string path = write_checkpoint(
      dir, 7, s, "case", [&](StateVisitor& v) { in.visit(v); }, 1);
  std::string bytes;
  {
    std::ifstream f(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(f), {});
  }
  const std::string copy = dir + "/copy.h5";
  const auto same_as_written = [&](Checkpoint& c) {
    Values out;
    c.restore([&](StateVisitor& v) { out.visit(v); });
    bool same = out.clock.t == in.clock.t && out.times == in.times && c.case_text() == "case" &&
                c.particles().size() == s.size();
    for (std::size_t i = 0; same && i < s.size(); ++i)
      same = c.particles().x[i] == s.x[i] && c.particles().tau_xz[i] == s.tau_xz[i];
    return same;
  };
  int detected = 0, harmless = 0;
  // 1500 bytes picked at random (a fixed seed) of the ~60 kB; every byte takes about 2 minutes.
  std::uint64_t seed = 12345;
  for (int k = 0; k < 1500; ++k) {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    const std::size_t at = (seed >> 33) % bytes.size();
    std::string b = bytes;
    b[at] = static_cast<char>(b[at] ^ 0x04);
    std::ofstream(copy, std::ios::binary | std::ios::trunc) << b;
    try {
      Checkpoint c = Checkpoint::read(copy);
      if (!same_as_written(c)) ADD_FAILURE() << "a flip at byte " << at << " reads back as a different checkpoint";
      ++harmless;  // unused space
    } catch (const CheckpointError&) {
      ++detected;
    }
  }
  EXPECT_GT(detected, 0);
  std::printf("%zu bytes: %d flips detected, %d in unused space\n", bytes.size(), detected, harmless);
  RecordProperty("flips_detected", detected);
  RecordProperty("flips_harmless", harmless);
  for (std::size_t len : {bytes.size() - 1, bytes.size() / 2, std::size_t{100}, std::size_t{0}}) {
    std::ofstream(copy, std::ios::binary | std::ios::trunc) << bytes.substr(0, len);
    EXPECT_THROW(Checkpoint::read(copy), CheckpointError) << len << " bytes";
  }
}

}  // namespace
}  // namespace wavesph
