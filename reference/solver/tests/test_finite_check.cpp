// A NaN appearing in a run stops the solver with a NumericalError naming the step, the body and
// a contact of that body (issue 10 item 4), within SolverOptions::finite_check_every steps.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "reference/solver/builder.hpp"
#include "reference/solver/numerical_error.hpp"
#include "reference/solver/solver.hpp"
#include "reference/solver/tests/test_laws.hpp"

using namespace demkit::ref;
using V3 = Eigen::Vector3d;

TEST(FiniteCheck, NanStopsTheRunNamingStepBodyAndContact) {
  DemSystem s;
  set_uniform_law(s, test_laws::law());                    // linear, e = 0.4, no friction
  add_sphere_body(s, V3(0, 0, 5e-3), 0.5e-3, 1e4);         // far away, stays finite
  add_sphere_body(s, V3::Zero(), 0.5e-3, 1e4);             // body 1
  add_sphere_body(s, V3(1e-3 - 1e-5, 0, 0), 0.5e-3, 1e4);  // touching body 1
  s.dt = 1e-7;
  SolverOptions opt;
  opt.finite_check_every = 16;
  Solver solver(std::move(s), opt);
  solver.run(20);
  solver.system().bodies.velocity[1].x() = std::numeric_limits<double>::quiet_NaN();
  try {
    solver.run(100);
    FAIL() << "no NumericalError";
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.body, 1u) << m;
    EXPECT_EQ(e.step, 32u) << m;  // the first check after the NaN (steps 16, 32, ...)
    EXPECT_NE(m.find("step 32"), std::string::npos) << m;
    EXPECT_NE(m.find("body 1 "), std::string::npos) << m;
    EXPECT_NE(m.find("contact: spheres 1 and 2"), std::string::npos) << m;
  }
}

TEST(FiniteCheck, FiniteRunIsNotStopped) {
  DemSystem s;
  set_uniform_law(s, test_laws::law());  // linear, e = 0.4, no friction
  add_sphere_body(s, V3::Zero(), 0.5e-3, 1e4);
  add_sphere_body(s, V3(1e-3 - 1e-5, 0, 0), 0.5e-3, 1e4);
  s.dt = 1e-7;
  SolverOptions opt;
  opt.finite_check_every = 1;
  Solver solver(std::move(s), opt);
  EXPECT_NO_THROW(solver.run(500));
}
