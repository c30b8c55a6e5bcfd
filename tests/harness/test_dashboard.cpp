// The Python dashboard, headless: a log with simulated and measured maps and forces, solver
// status and every kind of fault (garbage, a truncated message, an inconsistent map, a
// duplicate, an out-of-order message) renders a PNG, and each fault is counted.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <string>
#include <vector>

#include "seatfe_lcm/force_frame.hpp"
#include "seatfe_lcm/pressure_frame.hpp"
#include "seatfe_lcm/solver_status.hpp"

namespace fs = std::filesystem;

namespace {

std::string tmp(const std::string& name) { return std::string(SEATFE_TEST_TMP) + "/" + name; }

struct Log {
  lcm::LogFile file;
  int64_t ts = 0;
  explicit Log(const std::string& path) : file(path, "w") {}
  void raw(const std::string& channel, const std::vector<uint8_t>& bytes) {
    lcm::LogEvent e;
    e.eventnum = 0;
    e.timestamp = ts += 1000;
    e.channel = channel;
    e.datalen = static_cast<int32_t>(bytes.size());
    e.data = const_cast<uint8_t*>(bytes.data());
    file.writeEvent(&e);
  }
  template <class M>
  std::vector<uint8_t> bytes(const M& m) {
    std::vector<uint8_t> b(static_cast<std::size_t>(m.getEncodedSize()));
    m.encode(b.data(), 0, static_cast<int>(b.size()));
    return b;
  }
  template <class M>
  void put(const std::string& channel, const M& m) {
    raw(channel, bytes(m));
  }
};

seatfe_lcm::pressure_frame map(const std::string& source, int64_t seq, float peak) {
  seatfe_lcm::pressure_frame p;
  p.header = {source, "SPA0", "t1", seq, 1.0, "test-run-1", 0, "seatfe test"};
  p.support = "SP";
  p.rows = p.cols = 48;
  p.pitch_mm = 10.16;
  p.threshold_kpa = 0.1;
  p.n = 48 * 48;
  p.kpa.assign(48 * 48, 0.0f);
  for (int r = 10; r < 30; ++r)
    for (int c = 14; c < 34; ++c) p.kpa[static_cast<std::size_t>(r * 48 + c)] = peak * r / 30.0f;
  return p;
}

seatfe_lcm::force_frame forces(const std::string& source, double fz_sp) {
  seatfe_lcm::force_frame f;
  f.header = {source, "SPA0", "t1", 0, 1.0, "test-run-1", 0, "seatfe test"};
  f.n = 3;
  f.support = {"SB", "SP", "FS"};
  f.fx_global_n = {-10.0, 2.0, 5.0};
  f.fz_global_n = {-5.0, fz_sp, -120.0};
  f.fx_local_n = f.fx_global_n;
  f.fz_local_n = f.fz_global_n;
  f.tilt_deg = {10.0, 0.0, 0.0};
  f.sum_fx_n = -3.0;
  f.sum_fz_n = 0.0;
  f.body_weight_n = 784.8;
  return f;
}

seatfe_lcm::solver_status status(int64_t seq) {
  seatfe_lcm::solver_status s;
  s.header = {"simulation", "SPA0", "t1",         seq, 0.1 * static_cast<double>(seq),
              "test-run-1", 0,      "seatfe test"};
  s.phase = "transient";
  s.iteration = 100 * seq;
  s.residual = std::pow(10.0, -static_cast<double>(seq));
  s.kinetic_energy = 50.0 / static_cast<double>(seq + 1);
  s.internal_energy = s.external_work = 0.0;
  s.progress = 0.1 * static_cast<double>(seq);
  return s;
}

long count(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return -1;
  return std::stol(json.substr(at + key.size() + 4));
}

}  // namespace

TEST(Dashboard, RendersAReplayedLogHeadlessAndCountsFaults) {
  if (!fs::exists(SEATFE_DASHBOARD_PYTHON))
    FAIL() << SEATFE_DASHBOARD_PYTHON << " is missing: bash scripts/setup.sh makes it";
  const std::string log = tmp("dashboard.lcmlog"), png = tmp("dashboard.png");
  fs::remove(log);
  fs::remove(png);
  {
    Log L(log);
    ASSERT_TRUE(L.file.good());
    L.put("SEATFE_PRESSURE_SIM", map("simulation", 0, 12.0f));
    L.put("SEATFE_PRESSURE_EXP", map("experiment", 0, 13.4f));
    L.put("SEATFE_FORCES_SIM", forces("simulation", -640.0));
    L.put("SEATFE_FORCES_EXP", forces("experiment", -653.0));
    for (int64_t s : {0, 1, 2, 2, 3, 4, 6, 5}) L.put("SEATFE_STATUS", status(s));  // dup, swap
    L.raw("SEATFE_FORCES_SIM", {1, 2, 3, 4, 5, 6, 7});                             // garbage
    auto cut = L.bytes(forces("experiment", -1.0));
    cut.resize(cut.size() / 2);
    L.raw("SEATFE_FORCES_EXP", cut);  // truncated
    auto bad = map("simulation", 1, 1.0f);
    bad.rows = 40;  // n no longer rows x cols
    L.put("SEATFE_PRESSURE_SIM", bad);
    auto nan = map("simulation", 2, 1.0f);  // a NaN would turn the shared colour scale
    nan.kpa[100] = std::nanf("");
    L.put("SEATFE_PRESSURE_SIM", nan);
    // a map whose element count is 2^31 - 1 or -1 (the bytes of a valid message otherwise):
    // refused by the decoder, no allocation, no exception out of the dashboard
    for (const uint32_t n : {0x7fffffffu, 0xffffffffu}) {
      seatfe_lcm::pressure_frame small = map("simulation", 3, 1.0f);
      small.rows = 2;
      small.cols = 3;
      small.n = 6;
      small.kpa.assign(6, 1.0f);
      auto b = L.bytes(small);
      const std::size_t at = b.size() - 6 * 4 - 4;  // n is just before the six floats
      b[at] = static_cast<uint8_t>(n >> 24);
      b[at + 1] = static_cast<uint8_t>(n >> 16);
      b[at + 2] = static_cast<uint8_t>(n >> 8);
      b[at + 3] = static_cast<uint8_t>(n);
      L.raw("SEATFE_PRESSURE_SIM", b);
    }
    // the measurement of another configuration, last: not drawn against SPA0's simulation
    auto other = forces("experiment", -643.0);
    other.header.configuration = "SPA10";
    other.header.sequence = 1;
    L.put("SEATFE_FORCES_EXP", other);
  }
  const std::string cmd = std::string(SEATFE_DASHBOARD_PYTHON) + " " + SEATFE_SOURCE_DIR +
                          "/harness/dashboard/seatfe_dashboard.py --log " + log + " --png " + png +
                          " --types " + SEATFE_LCM_PYTHON + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int st = pclose(p);
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << out;
  EXPECT_EQ(count(out, "received"), 19) << out;
  EXPECT_EQ(count(out, "malformed"), 6) << out;
  EXPECT_EQ(count(out, "duplicated"), 1) << out;
  EXPECT_EQ(count(out, "out_of_order"), 1) << out;
  EXPECT_EQ(count(out, "missing"), 0) << out;  // the gap at 5 was filled late
  EXPECT_EQ(count(out, "status"), 7) << out;
  EXPECT_NE(out.find("\"experiment SP\", \"simulation SP\""), std::string::npos) << out;
  EXPECT_NE(out.find("\"configuration\": \"SPA0\""), std::string::npos)
      << "the simulated configuration is drawn, with its own measurement\n"
      << out;
  // a real PNG of a 14 x 8 inch figure at 80 dpi with four panels drawn
  ASSERT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), 20000u);
  std::ifstream f(png, std::ios::binary);
  char sig[8];
  f.read(sig, 8);
  EXPECT_EQ(std::string(sig, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // the URL rule holds here too
  const std::string bad_url = std::string(SEATFE_DASHBOARD_PYTHON) + " " + SEATFE_SOURCE_DIR +
                              "/harness/dashboard/seatfe_dashboard.py --lcm tcpq://192.0.2.1:7700" +
                              " --types " + SEATFE_LCM_PYTHON + " > /dev/null 2>&1";
  EXPECT_NE(std::system(bad_url.c_str()), 0);
  // with no hub at the URL: a message and exit 4, no traceback
  const std::string no_hub = std::string(SEATFE_DASHBOARD_PYTHON) + " " + SEATFE_SOURCE_DIR +
                             "/harness/dashboard/seatfe_dashboard.py --lcm tcpq://127.0.0.1:1" +
                             " --types " + SEATFE_LCM_PYTHON + " 2>&1";
  FILE* q = popen(no_hub.c_str(), "r");
  ASSERT_NE(q, nullptr);
  std::string said;
  while (std::fgets(buf, sizeof buf, q)) said += buf;
  const int qs = pclose(q);
  EXPECT_TRUE(WIFEXITED(qs) && WEXITSTATUS(qs) == 4) << said;
  EXPECT_NE(said.find("cannot reach tcpq://127.0.0.1:1"), std::string::npos) << said;
  EXPECT_EQ(said.find("Traceback"), std::string::npos) << said;
}

// A lossless looped replay of both measured configurations: the publisher numbers its messages
// per channel, across configurations (0, 1, 2, ... for SPA0, SPA10, SPA0, ...), so the
// dashboard counts nothing missing (it counted 12 when it kept a stream per configuration).
TEST(Dashboard, ALoopedReplayIsNotMissingAnything) {
  if (!fs::exists(SEATFE_DASHBOARD_PYTHON))
    FAIL() << SEATFE_DASHBOARD_PYTHON << " is missing: bash scripts/setup.sh makes it";
  const std::string log = tmp("dashboard_loop.lcmlog");
  fs::remove(log);
  const std::string replay = std::string(SEATFE_CLI) + " replay --lcm 'file://" + log +
                             "?mode=w' --loop 3 --forces " + SEATFE_SOURCE_DIR +
                             "/data/experiments/experiment_forces.csv --pressure " +
                             SEATFE_SOURCE_DIR + "/data/experiments/experiment_pressure.csv";
  ASSERT_EQ(std::system((replay + " > /dev/null 2>&1").c_str()), 0);
  const std::string cmd = std::string(SEATFE_DASHBOARD_PYTHON) + " " + SEATFE_SOURCE_DIR +
                          "/harness/dashboard/seatfe_dashboard.py --log " + log + " --png " +
                          tmp("dashboard_loop.png") + " --types " + SEATFE_LCM_PYTHON + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  pclose(p);
  EXPECT_EQ(count(out, "received"), 12) << out;  // 2 configurations x 2 channels x 3 loops
  EXPECT_EQ(count(out, "missing"), 0) << out;
  EXPECT_EQ(count(out, "duplicated"), 0) << out;
  EXPECT_EQ(count(out, "out_of_order"), 0) << out;
}
