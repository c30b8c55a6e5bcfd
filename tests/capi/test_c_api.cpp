// The C API against the C++ API: c_api_drive (a C program, run before this test by ctest)
// solved two shipped decks through seatfe.h and wrote what it read back; here the same decks
// are solved through the C++ classes and every displacement, reaction and wall force compared.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "seatfe/contact/contact_system.hpp"
#include "seatfe/core/version.hpp"
#include "seatfe/io/keyword_reader.hpp"
#include "seatfe/seatfe.h"
#include "seatfe/solve/explicit_solver.hpp"
#include "seatfe/solve/quasi_static_solver.hpp"

namespace {

/// "key field values..." lines of c_api_drive's output, by "key field".
std::multimap<std::string, std::vector<double>> read_drive_output() {
  std::ifstream in(SEATFE_CAPI_OUT);
  EXPECT_TRUE(in.good()) << SEATFE_CAPI_OUT << " (written by the ctest c_api_drive)";
  std::multimap<std::string, std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key, field;
    ls >> key >> field;
    std::vector<double> v;
    std::string tok;
    while (ls >> tok) {
      try {
        v.push_back(std::stod(tok));
      } catch (const std::exception&) {  // names (metric) and the words of "time .. cycles .."
      }
    }
    rows.emplace(key + " " + field, v);
  }
  return rows;
}

template <class Solver, class Options>
void compare(const std::string& key, const std::string& deck, Options opt,
             const std::multimap<std::string, std::vector<double>>& rows) {
  seatfe::Model model = seatfe::io::read_keyword_file(deck);
  seatfe::contact::push_out_initial_penetrations(model);
  Solver solver(model, opt);
  const seatfe::solve::RunResult r = solver.run();
  ASSERT_TRUE(r.ok) << r.error;
  // time, cycles, ok
  const auto t = rows.find(key + " time");
  ASSERT_NE(t, rows.end());
  EXPECT_EQ(t->second.at(0), r.time);
  EXPECT_EQ(t->second.at(1), static_cast<double>(r.cycles));
  // displacements: the same arithmetic on one thread, so equal to the last digit printed
  const auto u = rows.find(key + " u");
  ASSERT_NE(u, rows.end());
  const auto& uc = solver.displacement();
  ASSERT_EQ(u->second.at(0), static_cast<double>(uc.size()));
  double umax = 0.0, dmax = 0.0;
  for (std::size_t i = 0; i < uc.size(); ++i) {
    umax = std::max(umax, std::abs(uc[i]));
    dmax = std::max(dmax, std::abs(u->second.at(i + 1) - uc[i]));
  }
  EXPECT_GT(umax, 1.0) << "the deck moves";
  EXPECT_LE(dmax, 1e-12 * umax) << key;
  // reactions and interfaces, in order
  auto [r0, r1] = rows.equal_range(key + " reaction");
  std::size_t k = 0;
  for (auto it = r0; it != r1; ++it, ++k) {
    ASSERT_LT(k, r.reactions.size());
    EXPECT_EQ(it->second.at(0), static_cast<double>(r.reactions[k].set_id));
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(it->second.at(1 + d), r.reactions[k].force[d], 1e-9) << key << " reaction " << k;
  }
  EXPECT_EQ(k, r.reactions.size());
  auto [c0, c1] = rows.equal_range(key + " interface");
  k = 0;
  for (auto it = c0; it != c1; ++it, ++k) {
    ASSERT_LT(k, r.contacts.size());
    EXPECT_EQ(it->second.at(0), static_cast<double>(r.contacts[k].id));
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(it->second.at(2 + d), r.contacts[k].force_on_master[d], 1e-9);
    EXPECT_EQ(it->second.at(5), r.contacts[k].active_nodes);
  }
  EXPECT_EQ(k, r.contacts.size());
}

}  // namespace

TEST(CApi, DeadLoadMatchesTheCppApi) {
  const auto rows = read_drive_output();
  seatfe::solve::ExplicitOptions o;
  compare<seatfe::solve::ExplicitSolver>(
      "dead_load", std::string(SEATFE_SOURCE_DIR) + "/data/examples/foam_block_dead_load.k", o,
      rows);
}

TEST(CApi, SphereOnFoamMatchesTheCppApi) {
  const auto rows = read_drive_output();
  const std::string deck = std::string(SEATFE_SOURCE_DIR) + "/data/examples/sphere_on_foam.k";
  seatfe::solve::QuasiStaticOptions o;
  o.initial_steps = seatfe::solve::initial_steps_of(seatfe::io::read_keyword_file(deck));
  compare<seatfe::solve::QuasiStaticSolver>("sphere", deck, o, rows);
}

// The header is C and C++: here compiled as C++, calling into libseatfe_c.
TEST(CApi, HeaderWorksFromCpp) {
  EXPECT_STREQ(seatfe_version_string(), seatfe::version());
  int major = -1, minor = -1, patch = -1;
  seatfe_version(&major, &minor, &patch);
  EXPECT_EQ(std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch),
            seatfe::version());
  EXPECT_EQ(seatfe_api_version(), SEATFE_C_API_VERSION);
  seatfe_model* m = nullptr;
  EXPECT_EQ(seatfe_load_deck("/nonexistent.k", &m), SEATFE_ERROR_INPUT);
  EXPECT_EQ(m, nullptr);
  EXPECT_NE(std::string(seatfe_last_error()).find("nonexistent.k"), std::string::npos);
}
