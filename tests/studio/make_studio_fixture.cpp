// The studio fixtures as files, for the command-line tests: `make_studio_fixture DIR` writes
//   DIR/game/models/test/twoparts.{mdl,vvd,dx90.vtx}  TwoBodyPartsDesc, $cdmaterials models/test/
//   DIR/game/materials/models/test/{cube,hat}.vmt     (cube_red is left missing)
//   DIR/lone/models/test/twoparts.mdl                 the .mdl alone (its siblings come from --game)
//   DIR/mismatch/models/test/cube.{mdl,vvd,dx90.vtx}  the cube with the .vvd's checksum 7
//   DIR/bad/models/test/garbage.mdl                   not a model
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "studio_writer.h"

namespace {

bool Save(const std::filesystem::path& path, const std::vector<std::byte>& bytes) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return static_cast<bool>(out);
}

std::vector<std::byte> Text(const std::string& s) {
  std::vector<std::byte> out;
  for (const char c : s) out.push_back(static_cast<std::byte>(c));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  const auto two = p9::test::WriteStudioModel(p9::test::TwoBodyPartsDesc());
  const auto game = dir / "game";
  bool ok = Save(game / "models/test/twoparts.mdl", two.mdl) && Save(game / "models/test/twoparts.vvd", two.vvd) &&
            Save(game / "models/test/twoparts.dx90.vtx", two.vtx);
  ok &= Save(game / "materials/models/test/cube.vmt", Text("\"VertexLitGeneric\" { \"$basetexture\" \"models/test/cube\" }\n"));
  ok &= Save(game / "materials/models/test/hat.vmt", Text("\"VertexLitGeneric\" { \"$basetexture\" \"models/test/hat\" }\n"));
  ok &= Save(dir / "lone/models/test/twoparts.mdl", two.mdl);
  auto cube = p9::test::WriteCubeModel();
  cube.vvd.at(8) = std::byte{7}, cube.vvd.at(9) = cube.vvd.at(10) = cube.vvd.at(11) = std::byte{0};
  ok &= Save(dir / "mismatch/models/test/cube.mdl", cube.mdl) && Save(dir / "mismatch/models/test/cube.vvd", cube.vvd) &&
        Save(dir / "mismatch/models/test/cube.dx90.vtx", cube.vtx);
  ok &= Save(dir / "bad/models/test/garbage.mdl", Text(std::string(600, '\x7f')));
  if (!ok) std::fprintf(stderr, "make_studio_fixture: cannot write into %s\n", dir.string().c_str());
  return ok ? 0 : 1;
}
