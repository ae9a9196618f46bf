#include "aerobull/render/still.hpp"

#include "aerobull/render/png_writer.hpp"

namespace aerobull::render {

Image renderStill(const mjModel* m, const mjData* d, const RenderSettings& settings,
                  const Overlay* overlay) {
  OffscreenRenderer renderer(m, settings);
  return renderer.render(m, d, overlay);
}

void renderStillToPng(const mjModel* m, const mjData* d, const RenderSettings& settings,
                      const std::string& png_path, const Overlay* overlay) {
  writePng(png_path, renderStill(m, d, settings, overlay));
}

}  // namespace aerobull::render
