# bitmap: image files (staged writes, round trips) and the contact sheet layout (labels drawn with
# OpenImageIO's render_text in DejaVu Sans).
p9_test(bitmap_tests
  SOURCES imageio_test.cpp contactsheet_test.cpp
  LIBS p9::bitmap OpenImageIO::OpenImageIO)
