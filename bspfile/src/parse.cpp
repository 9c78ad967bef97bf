// ParseBsp: header, lumps, decoders, then the cross-lump index checks.
#include <fstream>
#include <iterator>

#include "bytes.h"
#include "context.h"

namespace p9 {
namespace {

bool IsDecoded(int lump) {
  switch (lump) {
    case kLumpEntities: case kLumpPlanes: case kLumpTexdata: case kLumpVertexes: case kLumpTexinfo: case kLumpFaces:
    case kLumpEdges: case kLumpSurfedges: case kLumpDispinfo: case kLumpDispVerts: case kLumpGameLump: case kLumpPakfile:
    case kLumpCubemaps: case kLumpTexdataStringData: case kLumpTexdataStringTable: case kLumpDispTris:
    case kLumpNodes: case kLumpLeafs: case kLumpLeafFaces: case kLumpModels: case kLumpFacesHdr:
    case kLumpLighting: case kLumpWorldlights: case kLumpLeafAmbientIndex: case kLumpLeafAmbientLighting:
    case kLumpLightingHdr: case kLumpWorldlightsHdr: case kLumpLeafAmbientIndexHdr: case kLumpLeafAmbientLightingHdr:
      return true;
    default:
      return false;
  }
}

}  // namespace

std::optional<BspFile> ParseBsp(std::span<const std::byte> data, const std::string& name, Diagnostics& diagnostics) {
  BspFile file;
  bsp::ParseContext context{name, diagnostics, file, {}};
  if (!bsp::ReadHeader(context, data)) return std::nullopt;
  bsp::LoadLumps(context, data);
  bsp::ReadEntities(context);
  bsp::ReadGeometry(context);
  bsp::ReadTexdataStrings(context);
  bsp::ReadTree(context);
  bsp::ReadLighting(context);
  bsp::ReadGameLump(context, data);
  file.pakfile = std::move(context.lumps[kLumpPakfile]);
  for (int i = 0; i < kBspLumpCount; ++i)
    if ((!IsDecoded(i) || context.keep_raw[static_cast<std::size_t>(i)]) && !context.lumps[static_cast<std::size_t>(i)].empty())
      file.other_lumps.emplace_back(i, std::move(context.lumps[static_cast<std::size_t>(i)]));
  bsp::ValidateIndices(context);
  return file;
}

std::optional<BspFile> ReadBspFile(const std::filesystem::path& path, Diagnostics& diagnostics) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diagnostics.Error({path.string(), 0, 0}, "cannot open the file");
    return std::nullopt;
  }
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) {
    diagnostics.Error({path.string(), 0, 0}, "cannot read the file");
    return std::nullopt;
  }
  return ParseBsp(std::as_bytes(std::span(bytes)), path.string(), diagnostics);
}

}  // namespace p9
