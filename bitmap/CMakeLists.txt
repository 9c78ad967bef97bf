# bitmap — image files and labelled contact sheets (Source: bitmap). OpenImageIO reads and writes
# the files (written through tier1's StagedFiles) and draws the sheets' labels with render_text
# (FreeType) in DejaVu Sans from Debian's fonts-dejavu-core. The image type (`bitmap/image.h`) is
# header only, in `bitmap_headers`, which the shader API uses without linking bitmap.
set(P9_LABEL_FONT "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH
    "The font contact sheet labels are set in (fonts-dejavu-core)")
file(GLOB P9_BITMAP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
p9_library(bitmap TYPE SHARED SOURCES ${P9_BITMAP_SOURCES})
target_link_libraries(bitmap PUBLIC p9::bitmap_headers p9::tier1 PRIVATE OpenImageIO::OpenImageIO)
target_compile_definitions(bitmap PRIVATE P9_LABEL_FONT="${P9_LABEL_FONT}")
