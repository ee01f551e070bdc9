#include "reference/walls/wall_set.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace demkit::ref {

namespace {
bool finite(const Eigen::Vector3d& v) {
  return v.allFinite();
}
}  // namespace

std::size_t WallSet::add(const WallGeometry& g, const WallLaw& wall_law, std::string wall_name) {
  if (!finite(g.point) || !finite(g.normal) || std::abs(g.normal.norm() - 1.0) > 1e-12)
    throw std::invalid_argument("WallSet::add: wall point/normal must be finite, normal unit");
  if (g.kind != WallKind::plane && !(g.radius > 0.0 && std::isfinite(g.radius)))
    throw std::invalid_argument("WallSet::add: disk/cylinder radius must be > 0");
  if (g.kind == WallKind::cylinder_inside && !(g.zmin < g.zmax))
    throw std::invalid_argument("WallSet::add: cylinder needs zmin < zmax");
  double a = 0.0;
  if (g.kind == WallKind::disk) a = std::numbers::pi * g.radius * g.radius;
  if (g.kind == WallKind::cylinder_inside && std::isfinite(g.zmax - g.zmin))
    a = 2.0 * std::numbers::pi * g.radius * (g.zmax - g.zmin);

  name.push_back(std::move(wall_name));
  geometry.push_back(g);
  law.push_back(wall_law);
  area.push_back(a);
  velocity.push_back(Eigen::Vector3d::Zero());
  active.push_back(1);
  load.emplace_back();
  program.emplace_back();
  segment.push_back(0);
  segment_elapsed.push_back(0.0);
  segment_start.push_back(g.point);
  segment_armed.push_back(0);
  segment_start_time.push_back(time);
  return size() - 1;
}

std::size_t WallSet::find(std::string_view wall_name) const {
  for (std::size_t w = 0; w < name.size(); ++w)
    if (name[w] == wall_name) return w;
  return size();
}

void WallSet::set_area(std::size_t w, double a) {
  if (!(a > 0.0 && std::isfinite(a))) throw std::invalid_argument("WallSet::set_area: area > 0");
  area.at(w) = a;
}

void WallSet::set_program(std::size_t w, std::vector<MotionSegment> segments) {
  if (w >= size()) throw std::invalid_argument("WallSet::set_program: no such wall");
  for (const auto& s : segments) {
    if (!finite(s.velocity) || !std::isfinite(s.value))
      throw std::invalid_argument("WallSet::set_program: non-finite velocity or value");
    if ((s.stop == StopKind::time || s.stop == StopKind::travel) && s.value < 0.0)
      throw std::invalid_argument("WallSet::set_program: negative time/travel");
    if ((s.stop == StopKind::stress_at_least || s.stop == StopKind::stress_falls_to) &&
        !(area[w] > 0.0))
      throw std::invalid_argument("WallSet::set_program: stress condition on a wall without area");
  }
  program[w] = std::move(segments);
  start_segment(w, 0);
  const bool moving = !program[w].empty() && program[w][0].kind == SegmentKind::move;
  velocity[w] = active[w] && moving ? program[w][0].velocity : Eigen::Vector3d::Zero();
}

void WallSet::remove(std::size_t w) {
  if (w >= size()) throw std::invalid_argument("WallSet::remove: no such wall");
  deactivate(w);
}

void WallSet::deactivate(std::size_t w) {
  active[w] = 0;
  velocity[w].setZero();
  segment[w] = static_cast<std::uint32_t>(program[w].size());
}

void WallSet::start_segment(std::size_t w, std::uint32_t index) {
  segment[w] = index;
  segment_elapsed[w] = 0.0;
  segment_start[w] = geometry[w].point;
  segment_armed[w] = 0;
  segment_start_time[w] = time;
}

bool WallSet::stop_reached(std::size_t w, const MotionSegment& s) {
  // Slack against round-off of accumulated time / travel (a tiny fraction of one step).
  const double slack = 1e-3 * last_dt;
  switch (s.stop) {
  case StopKind::never:
    return false;
  case StopKind::time:
    return segment_elapsed[w] >= s.value - slack;
  case StopKind::travel:
    return (geometry[w].point - segment_start[w]).norm() >= s.value - slack * s.velocity.norm();
  case StopKind::force_at_least:
    return normal_load(w) >= s.value;
  case StopKind::stress_at_least:
    return stress(w) >= s.value;
  case StopKind::force_falls_to:
  case StopKind::stress_falls_to: {
    const double q = s.stop == StopKind::force_falls_to ? normal_load(w) : stress(w);
    if (q > s.value) {
      segment_armed[w] = 1;
      return false;
    }
    return segment_armed[w] != 0;
  }
  case StopKind::no_contacts:
    return load[w].contacts == 0;
  }
  return false;
}

int WallSet::step_motion(double dt) {
  last_dt = dt;
  int transitions = 0;
  for (std::size_t w = 0; w < size(); ++w) {
    if (!active[w]) {
      velocity[w].setZero();
      continue;
    }
    const auto& prog = program[w];
    while (segment[w] < prog.size()) {
      const MotionSegment& s = prog[segment[w]];
      if (s.kind == SegmentKind::remove) {
        ++transitions;
        deactivate(w);
        break;
      }
      if (!stop_reached(w, s)) break;
      ++transitions;
      start_segment(w, segment[w] + 1);
    }
    if (!active[w] || segment[w] >= prog.size()) {
      velocity[w].setZero();
      continue;
    }
    velocity[w] = prog[segment[w]].velocity;
    geometry[w].point += velocity[w] * dt;
    segment_elapsed[w] += dt;
  }
  time += dt;
  return transitions;
}

WallSample WallSet::sample(std::size_t w) const {
  WallSample s;
  s.t = time;
  s.wall = static_cast<std::uint32_t>(w);
  s.active = active[w] != 0;
  s.segment = segment[w];
  s.position = geometry[w].point;
  s.velocity = velocity[w];
  s.force = load[w].force;
  s.load = normal_load(w);
  s.stress = stress(w);
  s.contacts = load[w].contacts;
  return s;
}

}  // namespace demkit::ref
