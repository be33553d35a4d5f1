// SPDX-License-Identifier: MIT
// build.layering's wrong-way probe: the scene layer does not link the frame, so this must not
// build (build.layering expects "No such file" for the header below).
#include "donut/frame/cell_frame.hpp"

static_assert(sizeof(donut::CellFrame) > 0);
