#include "scene/pile_settings.h"

#include <string>

#include "scene/config_range.h"

namespace scene {
namespace {

SettleCriteria read_settle(const Config& settle, const SettleCriteria& c, const std::string& what) {
  SettleCriteria s;
  s.max_speed_m_s = settle.get<double>("max_speed_m_s", c.max_speed_m_s, Range::positive(), "m/s",
                                       "settled (" + what + "): the fastest particle is slower than this");
  s.kinetic_energy_J_kg = settle.get<double>("kinetic_energy_J_kg", c.kinetic_energy_J_kg, Range::positive(), "J/kg",
                                             "settled (" + what + "): kinetic energy per unit mass below this");
  s.hold_s = settle.get<double>("hold_s", c.hold_s, Range{0.0, 10.0}, "s", "both limits must hold this long on end");
  s.min_s = settle.get<double>("min_s", c.min_s, Range{0.0, 100.0}, "s", "no stage settles earlier than this");
  s.max_s = settle.get<double>("max_s", c.max_s, Range::positive(), "s",
                               "a stage that has not settled by then ends anyway (reported as not settled)");
  s.check_interval_s = settle.get<double>("check_interval_s", c.check_interval_s, Range::positive(), "s",
                                          "simulated time between two checks");
  if (s.max_s < s.min_s) settle.fail("max_s", "must not be less than min_s");
  return s;
}

}  // namespace

PileSettings read_pile_settings(const Config& cfg) {
  const PileSettings d;
  PileSettings s;
  const Config pile = cfg.section("pile");
  static const std::string modes[] = {"slope", "bed"};
  s.mode = pile.get_choice("mode", "slope", modes,
                           "slope: the gate goes and the pile flows (the paper); bed: the gate stays, a level bed struck "
                           "off at H") == "bed"
               ? PileMode::bed
               : PileMode::slope;
  s.height_m = pile.get<double>("height_m", d.height_m, Range::positive(), "m",
                                "H: after the flow every particle whose centroid is above H is removed (paper: 0.23, 0.31)");
  s.fill_margin = pile.get<double>("fill_margin", d.fill_margin, Range{1.0, 2.0}, "",
                                   "the box is filled until the settled surface reaches fill_margin x H");
  s.max_fill_batches = pile.get<int>("max_fill_batches", d.max_fill_batches, Range{1, 100}, "",
                                     "drops of particles into the box before the run gives up");
  s.fill_global_damping = pile.get<double>("fill_global_damping", d.fill_global_damping, Range{0.0, 0.9}, "",
                                           "alpha_d while the drops fall and settle (the flow uses the scene's global_damping)");
  s.flow_min_s = pile.get<double>("flow_min_s", d.flow_min_s, Range{0.0, 100.0}, "s",
                                  "the pile flows at least this long after the gate is removed");
  s.cut_slope_deg = pile.get<double>("cut_slope_deg", d.cut_slope_deg, Range{0.0, 60.0}, "deg",
                                     "> 0: cut the box's contents to this slope from the gate's foot before the gate goes "
                                     "(0: the paper's free flow)");
  s.gate_lift_speed_m_s = pile.get<double>(
      "gate_lift_speed_m_s", d.gate_lift_speed_m_s, Range{0.0, 100.0}, "m/s",
      "> 0: the gate rises at this speed and goes once clear of the grains (0: it goes in one step)");
  if (s.mode == PileMode::bed && s.gate_lift_speed_m_s > 0.0)
    pile.fail("gate_lift_speed_m_s", "must be 0 with pile.mode bed (the gate stays)");
  if (s.mode == PileMode::bed && s.cut_slope_deg > 0.0)
    pile.fail("cut_slope_deg", "must be 0 with pile.mode bed (a level bed has no slope to cut)");
  s.half_domain = pile.get<bool>("half_domain", d.half_domain, {}, "",
                                 "simulate y > 0 only, with a frictionless symmetry plate at y = 0 (docs/scene-format.md)");
  s.settle = read_settle(pile.section("settle"), d.settle, "the flow and the trimmed pile");
  s.drop_settle = read_settle(pile.section("drop_settle"), d.drop_settle,
                              "each drop into the box (loose: the next drop lands on it)");
  return s;
}

}  // namespace scene
