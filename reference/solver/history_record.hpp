// The contact history of the Solver, declared once: the fields of a pair contact and of a
// sphere–wall contact (ContactHistory, neighbor/contact_history.hpp, does the rest for every
// field: carry-over at neighbour rebuilds, reset at separation, the threads' copies of shared
// pairs, checkpoint read/write). A new history variable is one tag here and one entry in a list;
// the list's order is the checkpoint's payload order.
#pragma once

#include <cstdint>

#include "reference/contact/eepa.hpp"
#include "reference/contact/tangential.hpp"
#include "reference/neighbor/contact_history.hpp"

namespace demkit::ref {

namespace history {
// mirrored: kept in a thread's copy of a pair it shares with another thread (owner mode): the
// state the law reads. The others are the pair's latest results, read between steps.
struct Normal {  // plastic overlap delta_p^n (EEPA)
  using type = NormalState;
  static constexpr bool mirrored = true;
};
struct Spring {  // tangential spring (off in a scene without a tangential force)
  using type = TangentialState;
  static constexpr bool mirrored = true;
};
struct NormalForce {  // f_n applied (0 when apart): tensile counts, the finite check
  using type = double;
  static constexpr bool mirrored = false;
};
struct HysteresisForce {  // f_hys (0 when apart)
  using type = double;
  static constexpr bool mirrored = false;
};
struct Touching {  // in contact at the last force evaluation
  using type = std::uint8_t;
  static constexpr bool mirrored = true;
};
}  // namespace history

// Per listed pair, in pair order.
using PairHistory = ContactHistory<history::Normal, history::Spring, history::NormalForce,
                                   history::HysteresisForce, history::Touching>;
// Per sphere–wall slot (s * walls + w); walls keep no normal history (Hertz–Mindlin and the
// linear law).
using WallHistory = ContactHistory<history::Spring, history::Touching>;

}  // namespace demkit::ref
