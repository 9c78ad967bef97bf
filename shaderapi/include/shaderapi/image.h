// The CPU image type is bitmap's (bitmap/image.h, header only); this header keeps the shader API's
// include of it, with the format enums users of images here also take from types.h.
#pragma once

#include "bitmap/image.h"
#include "shaderapi/types.h"
