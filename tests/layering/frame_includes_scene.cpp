// SPDX-License-Identifier: MIT
// build.layering's right-way probe: the frame layer links the scene, so this builds.
#include "donut/scene/model.hpp"

static_assert(donut::kDefaultFps > 0);
