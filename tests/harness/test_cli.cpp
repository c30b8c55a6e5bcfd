// The seatfe command: help, usage errors, input errors (exit 2, message with file:line),
// a solver failure (exit 3, last good state written), a successful solve with its outputs, and
// the live LCM publisher (into a log file: loopback only).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <sstream>

#include "seatfe/io/frame_json.hpp"
#include "seatfe/io/keyword_reader.hpp"
#include "seatfe/io/keyword_writer.hpp"
#include "seatfe/io/toml_reader.hpp"
#include "seatfe_lcm/comparison_result.hpp"
#include "seatfe_lcm/force_frame.hpp"
#include "seatfe_lcm/metrics_frame.hpp"
#include "seatfe_lcm/pressure_frame.hpp"
#include "seatfe_lcm/solver_status.hpp"

namespace fs = std::filesystem;

namespace {
struct CliRun {
  int code;
  std::string out;
};
CliRun run(const std::string& args) {
  const std::string cmd = std::string(SEATFE_CLI) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}
std::string tmp(const std::string& name) { return std::string(SEATFE_TEST_TMP) + "/" + name; }
void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
std::string slurp(const std::string& path) {
  std::stringstream s;
  s << std::ifstream(path).rdbuf();
  return s.str();
}
}  // namespace

TEST(Cli, HelpAndUsage) {
  EXPECT_EQ(run("--help").code, 0);
  EXPECT_NE(run("--help").out.find("solve DECK"), std::string::npos);
  EXPECT_EQ(run("solve --help").code, 0);
  EXPECT_EQ(run("").code, 1);
  EXPECT_EQ(run("frobnicate").code, 1);
  EXPECT_EQ(run("solve").code, 1);
  EXPECT_EQ(run("solve a.k --bogus").code, 1);
  EXPECT_EQ(run("--version").code, 0);
}

// `seatfe sweep`: a bad plan stops before any case with the file, line and what was expected;
// a plan of one short case runs it, writes results.csv, and a second run reads it back.
TEST(Cli, SweepStopsOnABadPlanAndSkipsFinishedCases) {
  EXPECT_EQ(run("sweep --help").code, 0);
  EXPECT_EQ(run("sweep").code, 1);
  write(tmp("plan_bad.toml"),
        "[people.a]\nstature_m = 1.74\nmass_kg = 80\n[seats]\n"
        "spa_deg = [0, 45]\n");
  const CliRun bad = run("sweep " + tmp("plan_bad.toml") + " --out " + tmp("sweep_bad"));
  EXPECT_EQ(bad.code, 2) << bad.out;
  EXPECT_NE(bad.out.find("plan_bad.toml:5"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("seats.spa_deg"), std::string::npos) << bad.out;
  EXPECT_FALSE(std::filesystem::exists(tmp("sweep_bad")));
  write(tmp("plan_one.toml"),
        "name = \"one\"\n[people.a]\nstature_m = 1.74\nmass_kg = 80\n"
        "[body]\ncoarse = true\n[solver]\nmethod = \"explicit\"\n"
        "settle_s = 0.002\n");
  std::filesystem::remove_all(tmp("sweep_one"));
  const std::string cmd = "sweep " + tmp("plan_one.toml") + " --out " + tmp("sweep_one") +
                          " --data " + std::string(SEATFE_SOURCE_DIR) + "/data";
  const CliRun first = run(cmd);
  EXPECT_EQ(first.code, 0) << first.out;
  EXPECT_NE(first.out.find("1 of 1 cases done (1 in this run)"), std::string::npos) << first.out;
  EXPECT_NE(slurp(tmp("sweep_one/results.csv")).find("a_SPA0_SP2BA100,a,"), std::string::npos);
  const CliRun again = run(cmd);
  EXPECT_EQ(again.code, 0) << again.out;
  EXPECT_NE(again.out.find("1 of 1 cases done (0 in this run)"), std::string::npos) << again.out;
}

// --lcm-log on a sweep: each case a stream of its own (its name as the configuration, sequence
// numbers from 0 without gaps) ending with its metrics and a done status, and the sweep's own
// stream counting the cases ended up to progress 1; a warm-started case names its source in the
// table; a percentile gives the person the named size.
TEST(Cli, SweepPublishesAStreamPerCaseAndOneForTheSweep) {
  write(tmp("plan_lcm.toml"),
        "name = \"lcm\"\n[people.p]\npercentile = \"male-50th\"\n[seats]\nspa_deg = [0, 5]\n"
        "[body]\ncoarse = true\n[solver]\nmethod = \"explicit\"\nsettle_s = 0.002\n"
        "warm_settle_s = 0.001\n");
  const std::string log = tmp("sweep_lcm.log");
  std::filesystem::remove(log);
  std::filesystem::remove_all(tmp("sweep_lcm"));
  const CliRun r = run("sweep " + tmp("plan_lcm.toml") + " --out " + tmp("sweep_lcm") + " --data " +
                       std::string(SEATFE_SOURCE_DIR) + "/data --warm-start on" + " --lcm-log " +
                       log + " --lcm-rate 100000");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("from p_SPA0_SP2BA100"), std::string::npos) << r.out;
  const std::string csv = slurp(tmp("sweep_lcm/results.csv"));
  EXPECT_NE(csv.find("p_SPA5_SP2BA100,p,\"50th percentile male (Hybrid III"), std::string::npos)
      << csv;
  EXPECT_NE(csv.find(",1.753,78.2,5,100,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",done,\"\",p_SPA0_SP2BA100,"), std::string::npos) << csv;
  lcm::LogFile file(log, "r");
  ASSERT_TRUE(file.good());
  std::map<std::string, long> seq;  // per stream (configuration and trial)
  std::map<std::string, long> metrics;
  seatfe_lcm::solver_status sweep_last;
  std::map<std::string, seatfe_lcm::solver_status> last;
  for (const lcm::LogEvent* e = file.readNextEvent(); e; e = file.readNextEvent()) {
    if (e->channel == "SEATFE_STATUS") {
      seatfe_lcm::solver_status m;
      ASSERT_EQ(m.decode(e->data, 0, e->datalen), e->datalen);
      const std::string key = m.header.configuration + "|" + m.header.trial_id;
      EXPECT_EQ(m.header.sequence, seq[key]++) << key;
      last[key] = m;
    } else if (e->channel == "SEATFE_METRICS_SIM") {
      seatfe_lcm::metrics_frame m;
      ASSERT_EQ(m.decode(e->data, 0, e->datalen), e->datalen);
      ++metrics[m.header.configuration];
    }
  }
  for (const char* c : {"p_SPA0_SP2BA100|lcm", "p_SPA5_SP2BA100|lcm"}) {
    ASSERT_TRUE(last.count(c)) << c;
    EXPECT_EQ(last[c].phase, "done") << c;
    EXPECT_EQ(last[c].progress, 1.0) << c;
  }
  EXPECT_EQ(metrics["p_SPA0_SP2BA100"], 1);
  EXPECT_EQ(metrics["p_SPA5_SP2BA100"], 1);
  ASSERT_TRUE(last.count("lcm|sweep"));
  EXPECT_GE(seq["lcm|sweep"], 4);  // before and after each case, and the end
  EXPECT_EQ(last["lcm|sweep"].progress, 1.0);
  EXPECT_EQ(last["lcm|sweep"].iteration, 2);  // both cases ended
}

// Numbers on the command line are read whole: text after one, a fraction where a count is
// asked, or a value out of range is a usage error naming the option and what it got.
TEST(Cli, OptionValuesAreReadWhole) {
  const auto port = run("hub --port 17712x");
  EXPECT_EQ(port.code, 1);
  EXPECT_NE(port.out.find("--port: expected a whole number from 0 to 65535, got '17712x'"),
            std::string::npos)
      << port.out;
  const auto word = run("hub --port abc");
  EXPECT_EQ(word.code, 1);
  EXPECT_NE(word.out.find("got 'abc'"), std::string::npos) << word.out;
  EXPECT_EQ(word.out.find("stoi"), std::string::npos) << word.out;
  EXPECT_EQ(run("hub --port 70000").code, 1);
  const auto angle = run("run --spa 5x");
  EXPECT_EQ(angle.code, 1);
  EXPECT_NE(angle.out.find("--spa: expected a number, got '5x'"), std::string::npos) << angle.out;
  EXPECT_EQ(run("run --spa nan").code, 1);
  EXPECT_EQ(run("solve a.k --threads 2.5").code, 1);
  const auto dim = run("run --spa 5 --dim thigh_circumference=6o0");
  EXPECT_EQ(dim.code, 1);
  EXPECT_NE(dim.out.find("expected a number, got '6o0'"), std::string::npos) << dim.out;
  EXPECT_EQ(run("seat --foot 800,-450,x").code, 1);
}

// With no hub at the URL every LCM command says so and exits non-zero before any work (LCM's
// own client retried and then aborted inside select(); replay said it had published).
TEST(Cli, LcmCommandsSayWhenNoHubListens) {
  const std::string url = " --lcm tcpq://127.0.0.1:1";
  for (const std::string& cmd :
       {"compare" + url + " --for 1", "replay" + url, "run --spa 0 --coarse" + url}) {
    const auto r = run(cmd);
    EXPECT_EQ(r.code, 4) << cmd << "\n" << r.out;
    EXPECT_NE(r.out.find("cannot reach tcpq://127.0.0.1:1"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("published"), std::string::npos) << r.out;
  }
}

// The comparator stopped by SIGTERM (or Ctrl-C) prints its summary and exits 0; its output is
// written a line at a time, so a pipe receives it as it goes.
TEST(Cli, CompareStoppedBySignalKeepsItsSummary) {
  const auto r = run("compare --lcm memq:// --for 60 & p=$!; sleep 1; kill -TERM $p; wait $p");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("seatfe compare: 0 messages, 0 comparisons"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(stopped by SIGTERM)"), std::string::npos) << r.out;
}

TEST(Cli, InputErrorExitsTwoWithFileAndLine) {
  write(tmp("cli_bad.k"), "*KEYWORD\n*NODE\n1,0,x,0\n");
  const CliRun r = run("solve " + tmp("cli_bad.k"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("cli_bad.k:3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'x' is not a number"), std::string::npos) << r.out;
  EXPECT_EQ(run("solve " + tmp("does_not_exist.k")).code, 2);
  write(tmp("cli_unsup.k"), "*KEYWORD\n*CONSTRAINED_JOINT_REVOLUTE\n1,2,3,4\n");
  EXPECT_EQ(run("solve " + tmp("cli_unsup.k")).code, 2);
}

TEST(Cli, SolvesADeckAndWritesOutputs) {
  const std::string deck = std::string(SEATFE_SOURCE_DIR) + "/data/examples/foam_block_dead_load.k";
  const std::string out = tmp("cli_out");
  fs::remove_all(out);
  const CliRun r = run("solve " + deck + " --out " + out + " --quiet");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("finished"), std::string::npos);
  const std::string js = slurp(out + "/summary.json");
  EXPECT_NE(js.find("\"status\": \"ok\""), std::string::npos) << js;
  EXPECT_NE(js.find("\"reactions\""), std::string::npos);
  EXPECT_TRUE(fs::exists(out + "/foam_block_dead_load.pvd"));
  EXPECT_TRUE(fs::exists(out + "/foam_block_dead_load_0000.vtu"));
}

// The same deck quasi-statically: the same support reaction (the 4 kg dead load) and strain.
TEST(Cli, QuasiStaticSolveOfTheExampleDeck) {
  const std::string deck = std::string(SEATFE_SOURCE_DIR) + "/data/examples/foam_block_dead_load.k";
  const std::string out = tmp("cli_qs_out");
  fs::remove_all(out);
  const CliRun r = run("solve " + deck + " --quasi-static --out " + out + " --quiet --no-vtu");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("finished (quasi-static)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("spc set 1: (0, 0, 39.24) N"), std::string::npos) << r.out;
  const std::string js = slurp(out + "/summary.json");
  EXPECT_NE(js.find("\"solver\": \"quasi-static\""), std::string::npos) << js;
  EXPECT_NE(js.find("\"load_steps\": 10"), std::string::npos) << js;
  // the automatic choice of the linear solver (QS-3h) and its reason
  EXPECT_NE(js.find("\"linear_solver\": \"direct\""), std::string::npos) << js;
  EXPECT_NE(js.find("\"linear_solver_choice\": \"direct: the factor "), std::string::npos) << js;
  EXPECT_EQ(run("solve " + deck + " --quasi-static --explicit").code, 1);
  EXPECT_EQ(run("solve " + deck + " --quasi-static --iterative --direct").code, 1);
  // forced, the multigrid: the same reaction, no reason
  const CliRun mg =
      run("solve " + deck + " --quasi-static --iterative --out " + out + " --quiet --no-vtu");
  ASSERT_EQ(mg.code, 0) << mg.out;
  EXPECT_NE(mg.out.find("spc set 1: (0, 0, 39.24) N"), std::string::npos) << mg.out;
  const std::string jm = slurp(out + "/summary.json");
  EXPECT_NE(jm.find("\"linear_solver\": \"multigrid\""), std::string::npos) << jm;
  EXPECT_EQ(jm.find("linear_solver_choice"), std::string::npos) << jm;
}

TEST(Cli, SkipUnsupportedRunsAndListsThem) {
  write(tmp("cli_skip.k"),
        std::string("*KEYWORD\n*DATABASE_GLSTAT\n0.1\n*DATABASE_GLSTAT\n0.2\n") +
            "*NODE\n1,0,0,0\n2,1,0,0\n3,1,1,0\n4,0,1,0\n5,0,0,1\n6,1,0,1\n7,1,1,1\n8,0,1,1\n"
            "*PART\np\n1,1,1\n*SECTION_SOLID\n1,1\n*MAT_ELASTIC\n1,1e-9,1.0,0.3\n"
            "*ELEMENT_SOLID\n1,1,1,2,3,4,5,6,7,8\n*CONTROL_TERMINATION\n1e-5\n");
  const CliRun r = run("solve " + tmp("cli_skip.k") + " --skip-unsupported --no-vtu --out " +
                       tmp("cli_skip_out"));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("skipped 2 unsupported keyword(s): *DATABASE_GLSTAT x2 (first at " +
                       tmp("cli_skip.k") + ":2)"),
            std::string::npos)
      << r.out;
  const std::string summary = slurp(tmp("cli_skip_out") + "/summary.json");
  EXPECT_NE(summary.find("\"skipped_keyword_counts\": {\n    \"DATABASE_GLSTAT\": 2\n  }"),
            std::string::npos)
      << summary;
}

TEST(Cli, SolverFailureExitsThreeAndWritesLastGoodState) {
  write(tmp("cli_invert.k"),
        "*KEYWORD\n*NODE\n1,0,0,0\n2,10,0,0\n3,10,10,0\n4,0,10,0\n5,0,0,10\n6,10,0,10\n7,10,10,"
        "10\n8,0,10,10\n"
        "*PART\np\n1,1,1\n*SECTION_SOLID\n1,1\n*MAT_HYPERELASTIC_RUBBER\n1,1e-9,0.45,0\n1e-5\n"
        "*ELEMENT_SOLID\n77,1,1,2,3,4,5,6,7,8\n*SET_NODE_LIST\n1\n1,2,3,4\n*BOUNDARY_SPC_SET\n1,0,"
        "1,1,1\n"
        "*DEFINE_CURVE\n1\n0,1\n1,1\n*LOAD_NODE_POINT\n7,3,1,-100\n*CONTROL_TERMINATION\n1.0\n");
  const std::string out = tmp("cli_invert_out");
  fs::remove_all(out);
  const CliRun r = run("solve " + tmp("cli_invert.k") + " --out " + out);
  EXPECT_EQ(r.code, 3) << r.out;
  EXPECT_NE(r.out.find("element 77 (part 1) inverted"), std::string::npos) << r.out;
  EXPECT_NE(slurp(out + "/summary.json").find("\"status\": \"failed\""), std::string::npos);
  EXPECT_TRUE(fs::exists(out + "/cli_invert_0001.vtu")) << "last good state after the initial one";
  EXPECT_NE(r.out.find("seatfe solve: solver failure: "), std::string::npos) << r.out;
  // a ramped load inverts it in cycle 2: the summary counts the one cycle that completed
  std::string ramp = slurp(tmp("cli_invert.k"));
  const std::string step = "*DEFINE_CURVE\n1\n0,1\n";
  ramp.replace(ramp.find(step), step.size(), "*DEFINE_CURVE\n1\n0,0\n");
  write(tmp("cli_invert_ramp.k"), ramp);
  const CliRun r2 = run("solve " + tmp("cli_invert_ramp.k") + " --no-vtu --out " + out + "2");
  EXPECT_EQ(r2.code, 3) << r2.out;
  EXPECT_NE(r2.out.find("(transient, cycle 2)"), std::string::npos) << r2.out;
  EXPECT_NE(r2.out.find(" in 1 cycles"), std::string::npos) << r2.out;
  EXPECT_NE(slurp(out + "2/summary.json").find("\"cycles\": 1,"), std::string::npos);
}

// --lcm: a solve publishes its status and support forces into an LCM log (loopback file
// transport); every message decodes, sequence numbers run without gaps, the last status says
// done, and the last force frame equals the summary's wall force. Non-loopback URLs are refused.
TEST(Cli, PublishesStatusAndForcesOverLcm) {
  const std::string deck = std::string(SEATFE_SOURCE_DIR) + "/data/examples/sphere_on_foam.k";
  const std::string log = tmp("cli_lcm.log"), out = tmp("cli_lcm_out");
  std::filesystem::remove(log);
  const CliRun r = run("solve " + deck + " --quiet --no-vtu --out " + out + " --config SPA10" +
                       " --lcm 'file://" + log + "?mode=w' --lcm-rate 100000");
  ASSERT_EQ(r.code, 0) << r.out;
  lcm::LogFile file(log, "r");
  ASSERT_TRUE(file.good());
  long n_status = 0, n_forces = 0, n_newton = 0, last_iteration = 0;
  double smallest_residual = 1e300;
  seatfe_lcm::solver_status last_status;
  seatfe_lcm::force_frame last_forces;
  for (const lcm::LogEvent* e = file.readNextEvent(); e; e = file.readNextEvent()) {
    if (e->channel == "SEATFE_STATUS") {
      ASSERT_EQ(last_status.decode(e->data, 0, e->datalen), e->datalen);
      EXPECT_EQ(last_status.header.sequence, n_status++);
      EXPECT_EQ(last_status.header.configuration, "SPA10");
      if (last_status.phase == "quasi-static") {  // every Newton iteration, with its residual
        ++n_newton;
        EXPECT_GE(last_status.iteration, last_iteration);
        last_iteration = last_status.iteration;
        smallest_residual = std::min(smallest_residual, last_status.residual);
      }
    } else if (e->channel == "SEATFE_FORCES_SIM") {
      ASSERT_EQ(last_forces.decode(e->data, 0, e->datalen), e->datalen);
      EXPECT_EQ(last_forces.header.sequence, n_forces++);
    }
  }
  EXPECT_GE(n_status, 2);
  EXPECT_GE(n_forces, 2);
  EXPECT_GT(n_newton, last_status.iteration > 0 ? 2 : 0);
  EXPECT_GT(last_iteration, 2) << "the Newton iterations are counted";
  EXPECT_LT(smallest_residual, 1e-3) << "the residual is the solver's, not a constant";
  EXPECT_EQ(last_status.progress, 1.0);
  ASSERT_EQ(last_forces.n, 1);
  EXPECT_EQ(last_forces.support[0], "rigid wall 1");
  // the summary's wall force, third component of force_on_master_N
  const std::string js = slurp(out + "/summary.json");
  const auto at = js.find("\"force_on_master_N\"");
  ASSERT_NE(at, std::string::npos);
  std::string nums = js.substr(js.find('[', at) + 1);
  nums = nums.substr(0, nums.find(']'));
  std::replace(nums.begin(), nums.end(), ',', ' ');
  std::istringstream is(nums);
  double fx, fy, fz;
  is >> fx >> fy >> fz;
  EXPECT_NEAR(last_forces.fz_global_n[0], fz, 1e-9 * std::abs(fz));
  EXPECT_GT(fz, 1.0);
  const CliRun bad = run("solve " + deck + " --lcm tcp://192.0.2.1:7700");  // not loopback
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.out.find("not a loopback transport"), std::string::npos) << bad.out;
}

// seatfe replay: the measured tables as experimental frames; a looped replay keeps counting;
// a malformed table is an input error naming the file, line and column.
TEST(Cli, ReplaysTheMeasuredTables) {
  const std::string data = std::string(SEATFE_SOURCE_DIR) + "/data/experiments/";
  const std::string log = tmp("cli_replay.log");
  std::filesystem::remove(log);
  const CliRun r = run("replay --forces " + data + "experiment_forces.csv --pressure " + data +
                       "experiment_pressure.csv --loop 3 --lcm 'file://" + log + "?mode=w'");
  ASSERT_EQ(r.code, 0) << r.out;
  lcm::LogFile file(log, "r");
  ASSERT_TRUE(file.good());
  long nf = 0, nm = 0;
  for (const lcm::LogEvent* e = file.readNextEvent(); e; e = file.readNextEvent()) {
    if (e->channel == "SEATFE_FORCES_EXP") {
      seatfe_lcm::force_frame f;
      ASSERT_EQ(f.decode(e->data, 0, e->datalen), e->datalen);
      EXPECT_EQ(f.header.sequence, nf++);
      EXPECT_EQ(f.header.source, "experiment");
      ASSERT_EQ(f.n, 3);
      if (f.header.configuration == "SPA10") {  // docs/reference/experiment.md's check value
        EXPECT_EQ(f.support[0], "SB");
        EXPECT_DOUBLE_EQ(f.fx_global_n[0], -126.2);
        EXPECT_DOUBLE_EQ(f.fx_local_n[0], -143.5);
        EXPECT_DOUBLE_EQ(f.tilt_deg[0], 20.0);
        // Sum_Fz = sum of Fz + body weight (docs/reference/experiment.md); the table's rounding
        // leaves 0.2 N
        EXPECT_NEAR(f.fz_global_n[0] + f.fz_global_n[1] + f.fz_global_n[2] + f.body_weight_n,
                    f.sum_fz_n, 0.25);
      }
    } else if (e->channel == "SEATFE_METRICS_EXP") {
      seatfe_lcm::metrics_frame m;
      ASSERT_EQ(m.decode(e->data, 0, e->datalen), e->datalen);
      EXPECT_EQ(m.header.sequence, nm++);
      if (m.header.configuration == "SPA10") {
        for (int k = 0; k < m.n; ++k) {
          if (m.name[k] == "PP_SP_kPa") {
            EXPECT_DOUBLE_EQ(m.value[k], 14.7);
          }
        }
      }
    }
  }
  EXPECT_EQ(nf, 6);
  EXPECT_EQ(nm, 6);
  write(tmp("bad_forces.csv"), "config,SPA_deg\nSPA0,zero\n");
  const CliRun bad = run("replay --forces " + tmp("bad_forces.csv") + " --pressure " + data +
                         "experiment_pressure.csv --lcm memq://");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("bad_forces.csv:2: SPA_deg: expected a number, found 'zero'"),
            std::string::npos)
      << bad.out;
  EXPECT_EQ(run("replay --lcm tcp://192.0.2.1:7700").code, 1);
}

// --lcm-log writes the messages it publishes live into an LCM log at once (and alone, without
// --lcm): the same status and force messages, sequence numbers from 0.
TEST(Cli, PublishesLiveAndLogsAtOnce) {
  const std::string deck = std::string(SEATFE_SOURCE_DIR) + "/data/examples/sphere_on_foam.k";
  for (const std::string live : {" --lcm memq://", ""}) {
    const std::string log = tmp("cli_lcm_both.log");
    std::filesystem::remove(log);
    const CliRun r = run("solve " + deck + " --quiet --no-vtu --out " + tmp("cli_lcm_both") + live +
                         " --lcm-log " + log);
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("the log " + log), std::string::npos) << r.out;
    lcm::LogFile file(log, "r");
    ASSERT_TRUE(file.good());
    long n_status = 0, n_forces = 0;
    for (const lcm::LogEvent* e = file.readNextEvent(); e; e = file.readNextEvent()) {
      if (e->channel == "SEATFE_STATUS") {
        seatfe_lcm::solver_status st;
        ASSERT_EQ(st.decode(e->data, 0, e->datalen), e->datalen);
        EXPECT_EQ(st.header.sequence, n_status++);
      } else if (e->channel == "SEATFE_FORCES_SIM") {
        ++n_forces;
      }
    }
    EXPECT_GE(n_status, 2) << live;
    EXPECT_GE(n_forces, 2) << live;
  }
  EXPECT_EQ(run("solve " + deck + " --lcm-log 'x?mode=r'").code, 1);
}

// seatfe compare: a log with an experimental and a simulated force frame of SPA10 (the latter
// 10 N more on the seat pan), a duplicate, an out-of-order frame, a gap and a garbage message;
// the comparator publishes D = 10 N and D % = 100 * 10 / 643 and counts each fault.
TEST(Cli, ComparesSimulationWithExperimentAndCountsFaults) {
  const std::string in = tmp("cmp_in.log"), out = tmp("cmp_out.log");
  std::filesystem::remove(in);
  std::filesystem::remove(out);
  {
    lcm::LogFile log(in, "w");
    ASSERT_TRUE(log.good());
    int64_t ts = 0;
    auto put = [&](const std::string& ch, const auto& msg) {
      std::vector<uint8_t> buf(static_cast<std::size_t>(msg.getEncodedSize()));
      msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
      lcm::LogEvent e;
      e.eventnum = 0;
      e.timestamp = ts += 10;
      e.channel = ch;
      e.datalen = static_cast<int32_t>(buf.size());
      e.data = buf.data();
      log.writeEvent(&e);
    };
    auto frame = [](const char* src, int64_t seq, double fz_sp, const char* run = "test-run-1") {
      seatfe_lcm::force_frame f;
      f.header = {src, "SPA10", src, seq, 0.0, run, 0, "seatfe test"};
      f.n = 1;
      f.support = {"SP"};
      f.fx_global_n = {113.9};
      f.fz_global_n = {fz_sp};
      f.fx_local_n = {0.5};
      f.fz_local_n = {-653.0};
      f.tilt_deg = {10.0};
      f.sum_fx_n = -2.5;
      f.sum_fz_n = -4.3;
      f.body_weight_n = 784.8;
      return f;
    };
    put("SEATFE_FORCES_EXP", frame("experiment", 0, -643.0));
    put("SEATFE_FORCES_SIM", frame("simulation", 0, -633.0));
    put("SEATFE_FORCES_SIM", frame("simulation", 0, -633.0));  // duplicate
    put("SEATFE_FORCES_SIM", frame("simulation", 2, -633.0));  // one missing (sequence 1)
    put("SEATFE_FORCES_SIM", frame("simulation", 1, -633.0));  // out of order
    ts += 600000000;  // ten minutes later in the log: read as fast as possible, not waited for
    std::vector<uint8_t> junk(7, 0xAB);
    lcm::LogEvent e;
    e.eventnum = 0;
    e.timestamp = ts += 10;
    e.channel = "SEATFE_FORCES_SIM";
    e.datalen = 7;
    e.data = junk.data();
    log.writeEvent(&e);  // malformed
    // a force frame of no support whose count is then made 2^31 - 1 or -1: refused before the
    // generated decoder could throw or allocate (it aborted the comparator)
    for (const uint32_t n : {0x7fffffffu, 0xffffffffu}) {
      seatfe_lcm::force_frame f = frame("simulation", 9, -633.0);
      f.n = 0;
      f.support.clear();
      f.fx_global_n.clear();
      f.fz_global_n.clear();
      f.fx_local_n.clear();
      f.fz_local_n.clear();
      f.tilt_deg.clear();
      std::vector<uint8_t> b(static_cast<std::size_t>(f.getEncodedSize()));
      f.encode(b.data(), 0, static_cast<int>(b.size()));
      const std::size_t at = b.size() - 3 * 8 - 4;  // n, then the three sums
      for (int k = 0; k < 4; ++k) b[at + k] = static_cast<uint8_t>(n >> (24 - 8 * k));
      lcm::LogEvent h;
      h.eventnum = 0;
      h.timestamp = ts += 10;
      h.channel = "SEATFE_FORCES_SIM";
      h.datalen = static_cast<int32_t>(b.size());
      h.data = b.data();
      log.writeEvent(&h);
    }
    // the simulation started again (the same trial id, a new run id): a new stream, its first
    // frame compared, not dropped as a duplicate of the old run's sequence 0
    put("SEATFE_FORCES_SIM", frame("simulation", 0, -633.0, "test-run-2"));
  }
  const auto t0 = std::chrono::steady_clock::now();
  const CliRun r =
      run("compare --quiet --lcm 'file://" + in + "?mode=r' --out 'file://" + out + "?mode=w'");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 60.0);
  EXPECT_NE(r.out.find("malformed 3, duplicated 1, out of order 1, missing 1"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("9 messages, 3 comparisons"), std::string::npos) << r.out;
  lcm::LogFile res(out, "r");
  ASSERT_TRUE(res.good());
  seatfe_lcm::comparison_result c;
  int n = 0;
  for (const lcm::LogEvent* ev = res.readNextEvent(); ev; ev = res.readNextEvent())
    if (ev->channel == "SEATFE_COMPARISON") {
      ASSERT_EQ(c.decode(ev->data, 0, ev->datalen), ev->datalen);
      ++n;
    }
  ASSERT_GE(n, 2);  // after the first simulated frame and after the gap
  bool seen = false;
  for (int k = 0; k < c.n; ++k)
    if (c.quantity[k] == "Fz_SP_G") {
      seen = true;
      EXPECT_DOUBLE_EQ(c.d[k], 10.0);
      EXPECT_NEAR(c.d_pct[k], 100.0 * 10.0 / 643.0, 1e-12);
    }
  EXPECT_TRUE(seen);
  EXPECT_EQ(c.header.configuration, "SPA10");
}

TEST(Cli, SeatIsWrittenAsADeckThatReadsBack) {
  const std::string deck = tmp("seat_spa10.k");
  const std::string foam = std::string(SEATFE_SOURCE_DIR) + "/data/foam/seat_foam_estimated.csv";
  const auto r = run("seat --spa 10 --out " + deck + " --foam " + foam);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("SB: part"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("tilt 20.00 deg"), std::string::npos) << r.out;  // backrest at SPA10
  const seatfe::Model m = seatfe::io::read_keyword_file(deck);
  EXPECT_EQ(m.num_elements(), 2u * 48 * 48 * 4);
  EXPECT_EQ(m.rigid_walls.size(), 1u);
  const auto bad = run("seat --spa 75 --out " + deck + " --foam " + foam);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("seat: SPA: expected -45 < SPA < 60 degrees"), std::string::npos)
      << bad.out;
  EXPECT_EQ(run("seat --spa 10").code, 1);  // no --out
  const auto nofoam = run("seat --out " + deck + " --foam /nonexistent.csv");
  EXPECT_EQ(nofoam.code, 2);
  EXPECT_NE(nofoam.out.find("/nonexistent.csv: cannot open the foam curve file"),
            std::string::npos);
}

TEST(Cli, ReplaysARecordedMapCorrectedByTheLoadCells) {
  // a 2 x 3 export in N/cm^2: loaded sensors 1, 2, 3 kPa (0.3 kPa below the 0.7 kPa threshold)
  // integrate to 6 kPa x 161.29 mm^2 = 0.96774 N; load cells 1.93548 N: f_corr = 2
  const std::string map = tmp("recorded.txt");
  write(map,
        "Units:\tN/cm2\nThreshold:\t0.07\nFrame:\t7\nRows:\t2\nColumns:\t3\n"
        "Sensel Width (cm):\t1.27\nSensels:\n0.1\t0.2\t0.03\n0\t0.3\t0\n");
  const std::string log = tmp("cli_replay_map.log");
  std::filesystem::remove(log);
  const CliRun r = run("replay --map " + map +
                       " --support SP --normal-force 1.93548 --config SPA0"
                       " --lcm 'file://" +
                       log + "?mode=w'");
  ASSERT_EQ(r.code, 0) << r.out;
  lcm::LogFile file(log, "r");
  ASSERT_TRUE(file.good());
  int np = 0, nm = 0;
  for (const lcm::LogEvent* e = file.readNextEvent(); e; e = file.readNextEvent()) {
    if (e->channel == "SEATFE_PRESSURE_EXP") {
      seatfe_lcm::pressure_frame p;
      ASSERT_EQ(p.decode(e->data, 0, e->datalen), e->datalen);
      ++np;
      EXPECT_EQ(p.header.configuration, "SPA0");
      EXPECT_EQ(p.support, "SP");
      ASSERT_EQ(p.n, 6);
      EXPECT_NEAR(p.kpa[1], 4.0, 1e-5);  // 2 kPa x f_corr 2
      EXPECT_EQ(p.kpa[2], 0.0f);         // below the threshold: zero, as the mat reports it
      EXPECT_NEAR(p.threshold_kpa, 0.7, 1e-12);
    } else if (e->channel == "SEATFE_METRICS_EXP") {
      seatfe_lcm::metrics_frame m;
      ASSERT_EQ(m.decode(e->data, 0, e->datalen), e->datalen);
      ++nm;
      for (int k = 0; k < m.n; ++k) {
        if (m.name[k] == "fcorr_SP") {
          EXPECT_NEAR(m.value[k], 2.0, 1e-5);
        }
        if (m.name[k] == "CA_SP_mm2") {
          EXPECT_NEAR(m.value[k], 3 * 161.29, 1e-9);
        }
        if (m.name[k] == "PP_SP_kPa") {
          EXPECT_NEAR(m.value[k], 6.0, 1e-5);
        }
      }
    }
  }
  EXPECT_EQ(np, 1);
  EXPECT_EQ(nm, 1);
  const CliRun bad = run("replay --map /nonexistent.txt --lcm 'file://" + log + "?mode=w'");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("/nonexistent.txt: cannot open the pressure-mat export"),
            std::string::npos);
}

// A run is matched with the measurement of its seat and person, not of its name: --spa 10
// --sp2ba 100 is the measured SPA10 (the run's name is SPA10_SP2BA100); another person on the
// same seat is not compared, and says why.
TEST(Cli, RunFindsTheMeasurementOfItsSeatAndPerson) {
  const std::string data = std::string(SEATFE_SOURCE_DIR) + "/data";
  const std::string brief = " --coarse --settle 0.002 --explicit --no-vtu --data " + data;
  const auto r = run("run --spa 10 --sp2ba 100" + brief + " --out " + tmp("run_spa10_match"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("SPA10_SP2BA100, simulation against experiment"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("mean |D| global forces"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("no measurement of"), std::string::npos) << r.out;
  const auto other =
      run("run --spa 10 --stature 1.80" + brief + " --out " + tmp("run_spa10_other"));
  ASSERT_EQ(other.code, 0) << other.out;
  EXPECT_NE(other.out.find("SPA10 was measured on the reference subject (1.74 m, 80 kg"),
            std::string::npos)
      << other.out;
  EXPECT_EQ(other.out.find("simulation against experiment"), std::string::npos) << other.out;
}

TEST(Cli, RunsTheSeatingStudyOnTheCoarseBody) {
  const std::string data = std::string(SEATFE_SOURCE_DIR) + "/data";
  const std::string out = tmp("run_spa5");
  // a recorded seat pan map beside it: 48 x 48 sensors, a block of 10 x 8 at 0.2 N/cm^2 = 2 kPa
  // (CA 80 x 161.29 mm^2, PP = MP = 2 kPa: no measurement of SPA5, so not corrected)
  std::string xs =
      "Units:\tN/cm2\nThreshold:\t0.07\nFrame:\t1\nRows:\t48\nColumns:\t48\n"
      "Sensel Width (cm):\t1.27\nSensels:\n";
  for (int i = 0; i < 48; ++i)
    for (int j = 0; j < 48; ++j)
      xs +=
          std::string(i >= 5 && i < 15 && j >= 20 && j < 28 ? "0.2" : "0") + (j < 47 ? "\t" : "\n");
  const std::string rec = tmp("run_spa5_recorded.txt");
  write(rec, xs);
  // a configuration without a measurement, briefly (not settled, so the explicit settle only):
  // outputs and no comparison
  const auto r = run("run --spa 5 --coarse --settle 0.02 --explicit --no-vtu --data " + data +
                     " --out " + out + " --recorded SP=" + rec + ",flip-cols --deck " + out +
                     "/seating.k --dim it_distance=112");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("12 segments, 11 joints, 80.000 kg"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("measured dimensions: it_distance 112.0 mm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no measurement of SPA5_SP2BA100"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("time: build and mesh"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mm thick"), std::string::npos) << r.out;  // the skin (BD-10)
  const auto f = seatfe::io::read_frame_json_file(out + "/SPA5_SP2BA100.json");
  EXPECT_EQ(f.configuration, "SPA5_SP2BA100");
  EXPECT_TRUE(f.forces.has_value());
  EXPECT_TRUE(fs::exists(out + "/SPA5_SP2BA100_SP.png"));
  {  // the built model as a deck (body, seat, contacts, the moving foot support with its
     // friction): it reads back as the same model
    const seatfe::Model deck = seatfe::io::read_keyword_file(out + "/seating.k");
    EXPECT_GT(deck.num_elements(), 10000u);
    EXPECT_GT(deck.shells.size(), 1000u);  // the skin's membranes (BD-10)
    ASSERT_EQ(deck.rigid_walls.size(), 1u);
    // the feet's coefficient of the calibration file (the reference model's 0.4 without it)
    const double feet = seatfe::io::read_toml_file(data + "/calibration/seatfe_calibration.toml")
                            .number("friction.foot_support", 0.4);
    EXPECT_DOUBLE_EQ(deck.rigid_walls[0].friction, feet);
    EXPECT_NE(deck.rigid_walls[0].motion_curve, 0);  // the raise (ST-4)
    EXPECT_EQ(seatfe::io::write_keyword_string(deck),
              seatfe::io::write_keyword_string(seatfe::io::read_keyword_string(
                  seatfe::io::write_keyword_string(deck), "again.k")));
  }
  EXPECT_NE(r.out.find("(mean of 1 frames, threshold 0.70 kPa, not corrected: no measured "
                       "force): CA 12903 mm^2, PP 2.00 kPa, MP 2.00 kPa"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("80 recorded"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out + "/SPA5_SP2BA100_SP_vs_recorded.png"));
  {  // IHDR: 48 + 2 + 48 sensors of 8 pixels wide, 48 high
    std::ifstream png(out + "/SPA5_SP2BA100_SP_vs_recorded.png", std::ios::binary);
    unsigned char h[24] = {};
    png.read(reinterpret_cast<char*>(h), 24);
    EXPECT_EQ((h[16] << 24) | (h[17] << 16) | (h[18] << 8) | h[19], 784);
    EXPECT_EQ((h[20] << 24) | (h[21] << 16) | (h[22] << 8) | h[23], 384);
  }
  // a recording of another layout stops before the solve
  const std::string small = tmp("run_spa5_small.txt");
  write(small,
        "Units:\tkPa\nFrame:\t1\nRows:\t2\nColumns:\t3\nSensel Width (cm):\t1.27\nSensels:\n"
        "1 2 3\n4 5 6\n");
  const auto wrong = run("run --spa 5 --coarse --settle 0.02 --no-vtu --data " + data + " --out " +
                         out + " --recorded SP=" + small);
  EXPECT_EQ(wrong.code, 2);
  EXPECT_NE(wrong.out.find("the recorded map has 2 x 3 sensors"), std::string::npos) << wrong.out;
  EXPECT_EQ(wrong.out.find("solve:"), std::string::npos) << wrong.out;
  EXPECT_EQ(run("run --spa 5 --recorded FS=" + small + " --data " + data).code, 1);
  // usage and input errors
  EXPECT_EQ(run("run").code, 1);
  EXPECT_EQ(run("run --spa 5 " + data + "/scenarios/SPA0.toml").code, 1);  // both
  const auto missing = run("run /nonexistent/SPA7.toml");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("/nonexistent/SPA7.toml"), std::string::npos) << missing.out;
  const auto person = run("run --spa 5 --stature 3.0 --data " + data + " --out " + out);
  EXPECT_EQ(person.code, 2);
  EXPECT_NE(person.out.find("stature: expected 1.40 to 2.10 m"), std::string::npos) << person.out;
  // a measured dimension: an unknown name is an input error listing the known ones
  const auto dim = run("run --spa 5 --dim thigh_girth=600 --data " + data + " --out " + out);
  EXPECT_EQ(dim.code, 2);
  EXPECT_NE(dim.out.find("unknown body dimension \"thigh_girth\" (known: sitting_height"),
            std::string::npos)
      << dim.out;
  EXPECT_EQ(run("run --spa 5 --dim thigh_circumference --data " + data).code, 1);  // no =MM
  EXPECT_EQ(run("run --spa 5 --skin 9 --data " + data).code, 1);                   // 0 to 5 mm
}

// Decks that used to abort the command (exit 134) or hang: each is a named input error, exit 2;
// the keywords skipped before a later error are still listed, with their counts.
TEST(Cli, BadIncludesAndLateErrorsExitCleanly) {
  const std::string d = tmp("cli_includes");
  std::filesystem::create_directories(d);
  for (const char* inc : {"/dev/zero", "/tmp", "no_such_file.k"}) {
    write(d + "/inc.k", std::string("*KEYWORD\n*INCLUDE\n") + inc + "\n");
    const CliRun r = run("solve " + d + "/inc.k --out " + d + "/o");
    EXPECT_EQ(r.code, 2) << inc << ": " << r.out;
    EXPECT_NE(r.out.find("inc.k:3: *INCLUDE:"), std::string::npos) << r.out;
  }
  write(d + "/late.k",
        "*KEYWORD\n*DATABASE_GLSTAT\n1\n*DATABASE_MATSUM\n0.1\n*DATABASE_GLSTAT\n2\n*NODE\n1,x,0,"
        "0\n");
  const CliRun r = run("solve " + d + "/late.k --skip-unsupported --out " + d + "/o");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("skipped 3 unsupported keyword(s): *DATABASE_GLSTAT x2 (first at " + d +
                       "/late.k:2); *DATABASE_MATSUM x1"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("late.k:9: *NODE field 2 (X): 'x' is not a number"), std::string::npos)
      << r.out;
}

// The user guide's keyword table is what `seatfe solve --keywords` prints from the reader's
// catalogue (regenerate it with scripts/keyword_table.sh).
TEST(Cli, UserGuideKeywordTableIsTheCatalogue) {
  const CliRun r = run("solve --keywords");
  ASSERT_EQ(r.code, 0);
  const std::string guide = slurp(std::string(SEATFE_SOURCE_DIR) + "/docs/user-guide.md");
  const std::string b = "<!-- keywords:begin -->\n", e = "<!-- keywords:end -->";
  const auto i = guide.find(b), j = guide.find(e);
  ASSERT_NE(i, std::string::npos);
  ASSERT_NE(j, std::string::npos);
  EXPECT_EQ(guide.substr(i + b.size(), j - i - b.size()), r.out) << "run scripts/keyword_table.sh";
  EXPECT_NE(r.out.find("| `*SECTION_SOLID` | yes | SECID ELFORM"), std::string::npos);
}

// --units: one quasi-static cube under nodal loads, written in seatfe's units and in
// mm-ms-kg-kN (every value converted by hand), gives the same displacement and reaction in N.
TEST(Cli, UnitsConvertOnReadingAndTheSummarySaysSo) {
  auto deck = [](const char* rho, const char* e, const char* f, const char* t1, const char* dt0) {
    return std::string("*KEYWORD\n*NODE\n1,0,0,0\n2,10,0,0\n3,10,10,0\n4,0,10,0\n5,0,0,10\n") +
           "6,10,0,10\n7,10,10,10\n8,0,10,10\n*PART\np\n1,1,1\n*SECTION_SOLID\n1,2\n" +
           "*MAT_ELASTIC\n1," + rho + "," + e + ",0.3\n*ELEMENT_SOLID\n1,1,1,2,3,4,5,6,7,8\n" +
           "*SET_NODE_LIST\n1\n1,2,3,4\n*BOUNDARY_SPC_SET\n1,0,1,1,1\n*SET_NODE_LIST\n2\n" +
           "5,6,7,8\n*DEFINE_CURVE\n1\n0,1\n" + t1 + ",1\n*LOAD_NODE_SET\n2,3,1," + f + "\n" +
           "*CONTROL_TERMINATION\n" + t1 + "\n*CONTROL_IMPLICIT_GENERAL\n1," + dt0 + "\n";
  };
  write(tmp("cli_units_n.k"), deck("1e-9", "1.0", "-0.1", "1.0", "0.5"));
  write(tmp("cli_units_kn.k"), deck("1e-6", "1e-3", "-1e-4", "1000.0", "500.0"));
  const CliRun a =
      run("solve " + tmp("cli_units_n.k") + " --quiet --no-vtu --out " + tmp("cli_units_n"));
  const CliRun b = run("solve " + tmp("cli_units_kn.k") + " --units mm-ms-kg-kN --quiet " +
                       "--no-vtu --out " + tmp("cli_units_kn"));
  ASSERT_EQ(a.code, 0) << a.out;
  ASSERT_EQ(b.code, 0) << b.out;
  auto line = [](const std::string& out, const std::string& key) {
    const auto i = out.find(key);
    return i == std::string::npos ? std::string("(none)") : out.substr(i, out.find('\n', i) - i);
  };
  EXPECT_EQ(line(a.out, "max displacement"), line(b.out, "max displacement"));
  for (const CliRun* r : {&a, &b})  // 4 x 0.1 N (the x and y parts are round-off)
    EXPECT_NE(line(r->out, "reaction").find(", 0.4) N"), std::string::npos) << r->out;
  EXPECT_NE(slurp(tmp("cli_units_kn") + "/summary.json")
                .find("\"units\": \"mm, s, t, N, MPa (the deck in mm-ms-kg-kN, converted on "
                      "reading)\""),
            std::string::npos);
  // a static state carries no velocity
  const CliRun v = run("solve " + tmp("cli_units_n.k") + " --quiet --out " + tmp("cli_units_v"));
  ASSERT_EQ(v.code, 0) << v.out;
  const std::string vtu = slurp(tmp("cli_units_v") + "/cli_units_n_0001.vtu");
  EXPECT_NE(vtu.find("Name=\"displacement\""), std::string::npos);
  EXPECT_EQ(vtu.find("Name=\"velocity\""), std::string::npos);
  const CliRun c = run("solve " + tmp("cli_units_n.k") + " --units parsec");
  EXPECT_EQ(c.code, 1);
  EXPECT_NE(c.out.find("unknown unit system 'parsec' (known: mm-s-t-N"), std::string::npos)
      << c.out;
}
