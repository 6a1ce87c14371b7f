// Confirmation on new piles (confirmation.h) against cases whose answer is known by
// construction: piles that differ by their own chaos, an effect that is there and one that
// is not.
#include "analysis/confirmation.h"

#include <gtest/gtest.h>

#include "analysis/instrumental_effects.h"
#include "analysis/seeded_random.h"
#include "two_phases.h"

namespace analysis {
namespace {

using testing::two_phases;

// a pile's run: the same dig with its own chaos (a seeded +-2 N on every sample)
Record pile_run(std::uint64_t pile) {
  Record r;
  SeededRandom random(pile);
  for (int i = 0; i < 10; ++i) {
    r.time_s.push_back(i);
    r.force(Component::horizontal).push_back(10.0 * i + 2.0 * random.normal());
    r.force(Component::vertical).push_back((i < 5 ? -5.0 : 20.0) + 2.0 * random.normal());
  }
  return r;
}

Record plus_vertical(Record r, double from_N, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) r.force(Component::vertical)[i] += from_N;
  return r;
}

// the measurement: one more pile, its vertical cell reading 6 N high in the lift
const Record kMeasured = plus_vertical(pile_run(99), 6.0, 5, 10);

// the piles' spread: 2 N on every sample (the runs' chaos), plus 0.5 N of noise
ChaosProfile two_newton_chaos() {
  ChaosProfile c;
  for (Component k : {Component::horizontal, Component::vertical})
    c.variance[static_cast<std::size_t>(k)].assign(10, 4.0 + 0.25);
  return c;
}

TEST(Confirmation, AnEffectThatIsThereLowersItsCellOnEveryNewPile) {
  std::vector<PilePredictions> piles;
  for (std::uint64_t k = 1; k <= 3; ++k) piles.push_back({pile_run(k), plus_vertical(pile_run(k), 6.0, 5, 10)});
  const Confirmation c =
      confirm_on_piles(kMeasured, piles, two_phases(), two_newton_chaos(), Phase::rotate_and_lift, Component::vertical);
  EXPECT_TRUE(c.lowers_named_error);
  EXPECT_TRUE(c.confirmed) << c.reason;
  EXPECT_EQ(c.piles, 3u);
  EXPECT_EQ(c.cells.size(), 6u);  // whole record and two phases, two components
}

// The fit's own piles may hold a penetration that reads low; on new piles the same
// "effect" moves a cell the measurement never asked to move: it is worse there
TEST(Confirmation, AnEffectThatIsNotThereMakesACellWorseAndIsNotConfirmed) {
  std::vector<PilePredictions> piles;
  for (std::uint64_t k = 1; k <= 3; ++k) piles.push_back({pile_run(k), plus_vertical(pile_run(k), -8.0, 0, 5)});
  const Confirmation c = confirm_on_piles(kMeasured, piles, two_phases(), two_newton_chaos(), Phase::penetration, Component::vertical);
  EXPECT_FALSE(c.lowers_named_error);
  EXPECT_FALSE(c.confirmed);
  EXPECT_NE(c.reason.find("penetration vertical error worse"), std::string::npos) << c.reason;
  EXPECT_NE(c.reason.find("does not lower the error it was named for"), std::string::npos) << c.reason;
}

// a cell whose error moves by a fraction of a newton on every pile alike is not "worse":
// the change must also exceed 5 % of the error and a pile's scatter there
TEST(Confirmation, ASmallSteadyCostInAQuietCellIsNotWorse) {
  std::vector<PilePredictions> piles;
  for (std::uint64_t k = 1; k <= 3; ++k) {
    Record with = plus_vertical(pile_run(k), 6.0, 5, 10);
    for (double& f : with.force(Component::horizontal)) f += 1.5;
    piles.push_back({pile_run(k), with});
  }
  const Confirmation c =
      confirm_on_piles(kMeasured, piles, two_phases(), two_newton_chaos(), Phase::rotate_and_lift, Component::vertical);
  EXPECT_TRUE(c.confirmed) << c.reason;
}

TEST(Confirmation, InstrumentalTermsAreAppliedInTheModelsOrder) {
  ModelFit fit;
  fit.parameters = {{"sensor_offset.fz", 3.0, 0.1, 0.0, "N", false},
                    {"sensor_gain", 1.2, 0.01, 1.0, "", false},
                    {"time_lag", 2.0, 0.1, 0.0, "s", false}};
  const Record r = pile_run(5);
  PerComponent offset{};
  offset[static_cast<std::size_t>(Component::vertical)] = 3.0;
  const Record expected = instrumental::sensor_offset(instrumental::sensor_gain(instrumental::time_lag(r, 2.0), 1.2), offset);
  const Record got = with_instrumental_terms(r, fit);
  for (Component c : {Component::horizontal, Component::vertical})
    for (std::size_t i = 0; i < r.size(); ++i) EXPECT_DOUBLE_EQ(got.force(c)[i], expected.force(c)[i]);
}

}  // namespace
}  // namespace analysis
