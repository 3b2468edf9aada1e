#pragma once

// Test support: the core's recording DebugDraw under the viewer's name, for the viewer's no-GL
// tests (scene_test.cpp, strategy_overlays_test.cpp).

#include "core/draw/recording_draw.h"
#include "viewer/canvas.h"

namespace scout::viewer {

/// A Canvas that records what the scene asked it to draw.
using RecordingCanvas = RecordingDraw;

}  // namespace scout::viewer
