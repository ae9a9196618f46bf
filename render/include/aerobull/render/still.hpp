// A single still frame: `aerobull render SCENARIO --at T --png out.png`.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "aerobull/render/image.hpp"
#include "aerobull/render/offscreen_renderer.hpp"
#include "aerobull/render/overlays.hpp"

namespace aerobull::render {

/// Renders the state in `d` once (a fresh OSMesa context; ~0.1-0.3 s of setup).
/// @param overlay text panel, or nullptr for none.
/// @throws RenderError as OffscreenRenderer.
Image renderStill(const mjModel* m, const mjData* d, const RenderSettings& settings,
                  const Overlay* overlay = nullptr);

/// Renders the state in `d` once and writes it to `png_path` (atomically, see writePng).
/// @throws RenderError as OffscreenRenderer and writePng.
void renderStillToPng(const mjModel* m, const mjData* d, const RenderSettings& settings,
                      const std::string& png_path, const Overlay* overlay = nullptr);

}  // namespace aerobull::render
