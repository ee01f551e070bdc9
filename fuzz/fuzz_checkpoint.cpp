// Target: a checkpoint file (Solver::load_checkpoint, reference/solver/checkpoint.hpp), into the
// solver of a small fixed scene (three spheres with friction, a moving wall). Random bytes never
// pass the header's checksum, so the input edits a valid checkpoint instead:
//   byte 0     steps run before the checkpoint is taken (0-255)
//   byte 1     bit 0: recompute the payload checksum after the edit (reaches the payload parser
//              and its checks); bit 1: truncate to bytes 2-3 (little endian)
//   bytes 4-5  offset of the edit; the rest is XORed onto the checkpoint from there
// A CheckpointError is the documented refusal; anything else aborts. A checkpoint that loads is
// run on for 50 steps (a NumericalError there is the documented stop of a diverged run).
#include <algorithm>
#include <cstring>
#include <sstream>

#include "fuzz/fuzz_common.hpp"
#include "reference/solver/builder.hpp"
#include "reference/solver/checkpoint.hpp"
#include "reference/solver/numerical_error.hpp"
#include "reference/solver/solver.hpp"

namespace {
using namespace demkit::ref;
using V3 = Eigen::Vector3d;

Solver make_solver() {
  EepaParams p;
  p.k1 = 1000;
  p.k2 = 3000;
  p.f0 = -1e-3;
  p.e = 0.5;
  p.kt = 2000.0 / 7;
  p.mu = 0.5;
  p.mu_r = 0.01;
  DemSystem s;
  set_uniform_law(s, p);
  add_sphere_body(s, V3(0, 0, 5e-4), 5e-4, 1e4, 0, V3(0.01, 0, -0.1));
  add_sphere_body(s, V3(9.9e-4, 0, 5e-4), 5e-4, 1e4);
  add_clump_body(s, paired_particle(), V3(0, 2e-3, 1e-3));
  EepaParams lin;
  lin.k1 = lin.k2 = 1000;
  lin.e = 0.5;
  const std::size_t w = add_linear_wall(s, WallGeometry::plane(V3::Zero(), V3(0, 0, 1)), lin);
  s.walls.set_program(
      w, {MotionSegment::move_for(V3(0, 0, 0.01), 1e-5), MotionSegment::hold_for(1e-5)});
  s.gravity = V3(0, 0, -9.81);
  s.dt = 1e-7;
  return Solver(std::move(s));
}

std::uint64_t fnv(const char* p, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < n; ++i)
    h = (h ^ static_cast<unsigned char>(p[i])) * 0x100000001b3ull;
  return h;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 6) return 0;
  Solver a = make_solver();
  a.run(data[0]);
  std::stringstream ck;
  a.save_checkpoint(ck);
  std::string bytes = ck.str();
  const std::size_t off = data[4] | (std::size_t{data[5]} << 8);
  for (std::size_t i = 6; i < size && off + i - 6 < bytes.size(); ++i)
    bytes[off + i - 6] = static_cast<char>(bytes[off + i - 6] ^ static_cast<char>(data[i]));
  constexpr std::size_t kHeader = 7 * sizeof(std::uint64_t);
  if ((data[1] & 1) && bytes.size() >= kHeader) {
    const std::uint64_t h = fnv(bytes.data() + kHeader, bytes.size() - kHeader);
    std::memcpy(bytes.data() + kHeader - sizeof h, &h, sizeof h);
  }
  if (data[1] & 2) bytes.resize(std::min<std::size_t>(bytes.size(), data[2] | (data[3] << 8)));
  Solver b = make_solver();
  std::istringstream in(bytes);
  try {
    b.load_checkpoint(in);
    b.run(50);
  } catch (const CheckpointError&) {
  } catch (const NumericalError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: not a CheckpointError (the CLI would exit 3): %s\n", e.what());
    std::abort();
  }
  return 0;
}
