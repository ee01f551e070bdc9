// Running a Scene: the Solver plus what the scene adds around it, all between steps (never
// inside one): the velocity programs of fixed bodies, the CSV and VTK outputs, and observation
// helpers (coordination number over the free bodies, contact forces).
//
//     SceneRun run(load_scene_file("s.json"), "out/");   // out dir empty: write no outputs
//     while (!run.done()) { run.step(); ... observe run.solver() ... }
//     run.finish();                                        // commits the output files
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "reference/io/csv_series.hpp"
#include "reference/scene/scene.hpp"
#include "reference/solver/solver.hpp"

namespace demkit::ref::scene {

struct Coordination {
  std::size_t pairs = 0;   // distinct pairs of free bodies with touching spheres
  std::size_t bodies = 0;  // free bodies
  double z() const {
    return bodies ? 2.0 * static_cast<double>(pairs) / static_cast<double>(bodies) : 0.0;
  }
};

class SceneRun {
public:
  // Takes the scene's system into the Solver. out_dir: where the scene's outputs go ("" = none).
  explicit SceneRun(Scene scene, std::string out_dir = {});

  void step();
  bool done() const { return solver_.steps() >= meta_.steps; }
  // Runs the remaining steps, calling after_step (if given) after each.
  template <class F> void run(F&& after_step) {
    while (!done()) {
      step();
      after_step(*this);
    }
  }
  void run() {
    while (!done())
      step();
  }
  // Writes the last samples and commits the output files.
  void finish();

  const Solver& solver() const { return solver_; }
  Solver& solver() { return solver_; }
  const DemSystem& system() const { return solver_.system(); }
  // The scene's description (its `system` member is empty: the Solver owns the system).
  const Scene& scene() const { return meta_; }
  std::uint64_t total_steps() const { return meta_.steps; }

  // Contact force on body b (total force minus gravity), from the latest force computation.
  Eigen::Vector3d contact_force(std::uint32_t b) const;
  // Geometric coordination over the free bodies: spheres touch when their centre distance is
  // below the sum of the radii (the solver's contact criterion); fixed bodies and walls excluded.
  Coordination coordination() const;
  // The value of one output column now.
  double column(const OutputColumn& c) const;
  // Files written so far (relative to out_dir), for reports.
  const std::vector<std::string>& written() const { return written_; }

private:
  void apply_programs();
  void sample();

  Scene meta_;
  Solver solver_;
  std::string out_dir_;
  std::unique_ptr<io::CsvSeries> csv_;
  std::vector<std::pair<std::string, double>> vtk_files_;
  std::vector<std::string> written_;
  bool finished_ = false;
};

}  // namespace demkit::ref::scene
