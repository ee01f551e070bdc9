// The commit this binary was built from, as `git describe --always --dirty` gives it (generated
// at every build by cmake/build_id.cmake). Goldens record it ("binary"), so a golden says which
// binary produced its values.
#pragma once

namespace demkit::cases {

const char* build_id();

}  // namespace demkit::cases
