// The sprp game lump (public/gamebspfile.h): StaticPropDictLump_t[], StaticPropLeafLump_t[],
// StaticPropLump_t[] in the game lump's version.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "bspfile/bspfile.h"
#include "context.h"

namespace p9::bsp {

// False (and `out` empty) when the props are in a layout this reader does not know: the caller
// then keeps the game lump raw, so a write gives back the bytes it read.
[[nodiscard]] bool ReadStaticProps(const ParseContext& context, int version, std::span<const std::byte> data, BspStaticProps& out);
// Empty when props.version has no layout here (the writer then reports nothing and writes no sprp).
std::vector<std::byte> EncodeStaticProps(const BspStaticProps& props);
// True when EncodeStaticProps can write props.version (with props.v10_layout).
bool CanEncodeStaticProps(const BspStaticProps& props);

}  // namespace p9::bsp
