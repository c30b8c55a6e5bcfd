#pragma once
// Ways to a SeatingCase and the switches every front end offers (docs/theory/study.md, ST-5):
// from a scenario file or from seat angles, the coarse body, the quasi-static load path. The
// command line and the C API share them so both build the same model from the same input.
#include <memory>
#include <string>

#include "seatfe/solve/explicit_solver.hpp"
#include "seatfe/solve/quasi_static_solver.hpp"
#include "seatfe/study/scenario.hpp"
#include "seatfe/study/seating.hpp"

namespace seatfe::study {

/// The case of a scenario file: its seat (foams loaded), subject (stature and mass turned into
/// body dimensions, BD-1) and placement rules.
SeatingCase case_from_scenario(const study::Scenario& scenario);

/// A case named SPA<spa>_SP2BA<sp2ba> with both cushions of the given foam curve file (the
/// backrest with SHAPE 5, docs/reference/experiment.md) and the body of that stature (m) and mass
/// (kg). Throws InputError for a foam file that cannot be read.
SeatingCase case_from_angles(double spa_deg, double sp2ba_deg, double stature_m, double mass_kg,
                             const std::string& foam_csv);

/// The quick body: 16 mm flesh elements under the seat, 36/48 mm elsewhere, one-inch cushion
/// elements, two through the thickness (about 15k body elements).
void use_coarse_body(SeatingCase& c);

/// The body's mesh density relative to the default: its element sizes (fine, coarse, limb and
/// the surface's facet distance) times density^(-1/3), so about `density` times the elements
/// (study.md ST-9). The cushions keep their sizes (the mat's 12.7 mm pitch).
void scale_body_mesh(SeatingCase& c, double density);

/// The solver settings of the study's static equilibrium (study.md ST-2), for the quasi-static
/// load path and for Newton's method from an explicit settle (QS-9): pseudo-transient
/// continuation (QS-6a), friction's stick stiffness a hundredth of the penalty (CT-5a), the
/// residual to 1e-4 of the reference force.
solve::QuasiStaticOptions static_equilibrium_options();

/// The study's default answer (study.md ST-2): Newton's method (KINSOL, pseudo-transient
/// continuation) from the explicit settle's state at `time` (its loads), to the static
/// equilibrium. Returns the solver holding the equilibrium (or, when `result.ok` is false, the
/// last good state it reached; the settled state itself is left in `settled`).
std::unique_ptr<solve::QuasiStaticSolver> static_equilibrium_from(
    const SeatingModel& s, const solve::ExplicitSolver& settled, double time,
    solve::RunResult& result, solve::Observer* observer = nullptr, int threads = 0);

/// Turns a built seating model into a quasi-static one and returns the solver settings for it
/// (study.md ST-2): *CONTROL_IMPLICIT_GENERAL on, gravity at full strength over the pseudo-time
/// 0..1, the foot support's raise over 0.25..1, pseudo-transient continuation (QS-6a).
solve::QuasiStaticOptions use_quasi_static(SeatingModel& s);

}  // namespace seatfe::study
