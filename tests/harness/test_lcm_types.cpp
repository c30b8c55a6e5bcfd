// LCM message types: every type round-trips through encode/decode with the same values, and
// through the in-process (memq://) and log-file (file://) transports. Loopback only: the test
// environment sets LCM_DEFAULT_URL=memq:// and no test names another URL than these.
#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>
#include <string>
#include <vector>

#include "seatfe_lcm/comparison_result.hpp"
#include "seatfe_lcm/force_frame.hpp"
#include "seatfe_lcm/metrics_frame.hpp"
#include "seatfe_lcm/pressure_frame.hpp"
#include "seatfe_lcm/solver_status.hpp"

namespace {
seatfe_lcm::frame_header header(int64_t seq) {
  seatfe_lcm::frame_header h;
  h.source = "simulation";
  h.configuration = "SPA10";
  h.trial_id = "run-7";
  h.sequence = seq;
  h.time = 0.25 * static_cast<double>(seq);
  return h;
}

template <class T>
T round_trip(const T& m) {
  std::vector<uint8_t> buf(static_cast<std::size_t>(m.getEncodedSize()));
  EXPECT_EQ(m.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  T out;
  EXPECT_EQ(out.decode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
  return out;
}

seatfe_lcm::pressure_frame pressure(int64_t seq) {
  seatfe_lcm::pressure_frame p;
  p.header = header(seq);
  p.support = "SP";
  p.rows = p.cols = 48;
  p.pitch_mm = 12.7;
  p.threshold_kpa = 0.67;
  p.n = p.rows * p.cols;
  p.kpa.resize(static_cast<std::size_t>(p.n));
  for (int k = 0; k < p.n; ++k) p.kpa[k] = 0.01f * static_cast<float>(k % 97);
  return p;
}
}  // namespace

TEST(LcmTypes, EveryTypeRoundTrips) {
  const auto p = round_trip(pressure(3));
  EXPECT_EQ(p.header.configuration, "SPA10");
  EXPECT_EQ(p.header.sequence, 3);
  EXPECT_EQ(p.kpa.size(), 2304u);
  EXPECT_FLOAT_EQ(p.kpa[100], 0.03f);
  seatfe_lcm::force_frame f;
  f.header = header(1);
  f.n = 3;
  f.support = {"SB", "SP", "FS"};
  f.fx_global_n = {-126.2, 113.9, 9.8};
  f.fz_global_n = {-72.8, -643.0, -73.5};
  f.fx_local_n = {-143.5, 0.5, 9.8};
  f.fz_local_n = {-25.2, -653.0, -73.5};
  f.tilt_deg = {20, 10, 0};
  f.sum_fx_n = -2.5;
  f.sum_fz_n = -4.3;
  f.body_weight_n = 784.8;
  const auto f2 = round_trip(f);
  EXPECT_EQ(f2.support[2], "FS");
  EXPECT_DOUBLE_EQ(f2.fz_global_n[1], -643.0);
  EXPECT_DOUBLE_EQ(f2.body_weight_n, 784.8);
  seatfe_lcm::metrics_frame m;
  m.header = header(2);
  m.n = 2;
  m.name = {"CA_SP_mm2", "P_I_pct"};
  m.value = {165967, 37.2};
  const auto m2 = round_trip(m);
  EXPECT_EQ(m2.name[0], "CA_SP_mm2");
  EXPECT_DOUBLE_EQ(m2.value[1], 37.2);
  seatfe_lcm::solver_status s;
  s.header = header(4);
  s.phase = "quasi-static";
  s.iteration = 7;
  s.residual = 1e-7;
  s.kinetic_energy = 0;
  s.internal_energy = 535.2;
  s.external_work = 533.0;
  s.progress = 0.7;
  EXPECT_EQ(round_trip(s).iteration, 7);
  seatfe_lcm::comparison_result c;
  c.header = header(5);
  c.simulation_trial = "run-7";
  c.experiment_trial = "SPA10";
  c.n = 1;
  c.quantity = {"Fz_SP_G"};
  c.experiment = {-643.0};
  c.simulation = {-650.0};
  c.d = {-7.0};
  c.d_pct = {-100.0 * 7.0 / 643.0};
  const auto c2 = round_trip(c);
  EXPECT_DOUBLE_EQ(c2.d_pct[0], -100.0 * 7.0 / 643.0);
}

namespace {
struct Collector {
  std::vector<int64_t> seqs;
  std::size_t samples = 0;
  void on(const lcm::ReceiveBuffer*, const std::string&, const seatfe_lcm::pressure_frame* m) {
    seqs.push_back(m->header.sequence);
    samples = m->kpa.size();
  }
};
}  // namespace

TEST(LcmTypes, InProcessMemq) {
  lcm::LCM bus("memq://");
  ASSERT_TRUE(bus.good());
  Collector c;
  bus.subscribe("SEATFE_PRESSURE_SP", &Collector::on, &c);
  for (int k = 0; k < 5; ++k) {
    const auto p = pressure(k);
    ASSERT_EQ(bus.publish("SEATFE_PRESSURE_SP", &p), 0);
  }
  for (int k = 0; k < 5; ++k) ASSERT_GT(bus.handleTimeout(1000), 0);
  EXPECT_EQ(c.seqs, (std::vector<int64_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(c.samples, 2304u);
}

TEST(LcmTypes, LogFileWriteAndReplay) {
  const std::string path = std::string(SEATFE_TEST_TMP) + "/frames.lcmlog";
  {
    lcm::LCM log("file://" + path + "?mode=w");
    ASSERT_TRUE(log.good());
    for (int k = 0; k < 20; ++k) {
      const auto p = pressure(k);
      ASSERT_EQ(log.publish("SEATFE_PRESSURE_SP", &p), 0);
    }
  }
  lcm::LCM replay("file://" + path + "?mode=r&speed=0");
  ASSERT_TRUE(replay.good());
  Collector c;
  replay.subscribe("SEATFE_PRESSURE_SP", &Collector::on, &c);
  while (c.seqs.size() < 20 && replay.handleTimeout(2000) > 0) {
  }
  ASSERT_EQ(c.seqs.size(), 20u);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(c.seqs[k], k);
}
