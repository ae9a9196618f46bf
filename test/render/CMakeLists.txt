# render/ tests. They unset DISPLAY before creating any context (render_test_support.cpp), use
# tiny inline MJCF scenes (not models/, which has its own owner and tests), and need the
# ffmpeg/ffprobe programs on PATH. Every binary takes a few seconds: label fast.
find_package(PNG REQUIRED)  # the PNG test reads files back with libpng
aerobull_add_test(NAME render_unit_test
  SOURCES frame_clock_test.cpp camera_spec_test.cpp overlay_format_test.cpp process_test.cpp
          render_test_support.cpp
  LIBS aerobull::render aerobull::process
  LABELS fast)

aerobull_add_test(NAME render_image_test
  SOURCES offscreen_renderer_test.cpp renderer_startup_test.cpp render_test_support.cpp
  LIBS aerobull::render aerobull::angles
  LABELS fast)

aerobull_add_test(NAME render_video_test
  SOURCES video_test.cpp render_test_support.cpp
  LIBS aerobull::render
  LABELS fast
  TIMEOUT 120)

aerobull_add_test(NAME render_png_test
  SOURCES png_test.cpp render_test_support.cpp
  LIBS aerobull::render PNG::PNG
  LABELS fast)
