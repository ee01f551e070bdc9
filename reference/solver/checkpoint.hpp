// The checkpoint format of Solver::save_checkpoint / load_checkpoint (issue 10 item 6).
//
//   header   magic "DKMK2", bodies, spheres, walls, scene fingerprint, payload bytes, payload
//            checksum (7 x uint64, native byte order)
//   payload  time, step, every dynamic state array with its length (checkpoint.cpp)
//
// load_checkpoint refuses, with a message that says which, before it changes any state:
//   - a stream that is not a checkpoint, or one of the old format 1 (no fingerprint);
//   - a truncated one (fewer payload bytes than the header says);
//   - a corrupt one: the payload's checksum differs, as after a partial overwrite in place, when
//     the file keeps its old length but its head is new;
//   - a foreign one: other body, sphere or wall counts, or the same counts and another scene
//     fingerprint (sphere sizes, offsets and types, body masses and inertias, wall geometry and
//     programs, gravity, dt; not the positions and velocities the checkpoint restores).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "reference/solver/system.hpp"

namespace demkit::ref {

// What load_checkpoint throws (a std::runtime_error, so callers that catch those still do).
struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// FNV-1a (64 bit) over the static scene of a system, as listed above.
std::uint64_t scene_fingerprint(const DemSystem& sys);

}  // namespace demkit::ref
