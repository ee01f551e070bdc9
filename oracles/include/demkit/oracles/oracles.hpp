// demkit oracles — umbrella header.
#pragma once

#include "demkit/oracles/capture.hpp"
#include "demkit/oracles/closed_forms.hpp"
#include "demkit/oracles/collision.hpp"
#include "demkit/oracles/law.hpp"
#include "demkit/oracles/oblique.hpp"
#include "demkit/oracles/path.hpp"
