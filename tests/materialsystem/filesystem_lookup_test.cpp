// VMTs and VTFs found through the material system's FileSystem in a VPK and a map pakfile
// exactly as loose files are: the pakfile first, then the search paths in order; the origin of
// each file is reported.
#include "filesystem/zip.h"
#include "ms_fixture.h"
#include "vpk_writer.h"

namespace p9 {
namespace {

std::string AsText(const std::vector<std::byte>& bytes) { return {reinterpret_cast<const char*>(bytes.data()), bytes.size()}; }

std::vector<std::byte> Pixels(int count, std::uint8_t red) {
  std::vector<std::byte> out;
  for (int i = 0; i < count; ++i)
    for (const std::uint8_t c : {red, std::uint8_t{0}, std::uint8_t{0}, std::uint8_t{255}}) out.push_back(static_cast<std::byte>(c));
  return out;
}

class FileSystemLookupTest : public MaterialSystemTest {
 protected:
  // hl2_misc_dir.vpk + _000 beside the game folder: an 8x8 VTF (preload bytes in the tree) and a VMT.
  std::filesystem::path WriteGameVpk() {
    test::VtfSpec spec;
    spec.width = spec.height = 8;
    const std::string vtf = AsText(test::WriteVtf(spec, Pixels(64, 200)));
    const auto path = game.parent_path() / (game.filename().string() + "_misc_dir.vpk");
    test::WriteVpk(path, 2, {{"materials/vpk/wall.vtf", vtf, 0, 16},
                              {"materials/vpk/wall.vmt", "\"LightmappedGeneric\" { \"$basetexture\" \"vpk/wall\" }", -1, 0}});
    return path;
  }
};

TEST_F(FileSystemLookupTest, VmtAndVtfFromAVpk) {
  const auto vpk = WriteGameVpk();
  materials->AddSearchPath(vpk.string());
  ASSERT_TRUE(warnings.empty()) << warnings.front();
  ITexture* texture = materials->FindTexture("VPK\\Wall", TEXTURE_GROUP_WORLD);
  ASSERT_FALSE(texture->IsError()) << (warnings.empty() ? "" : warnings.front());
  EXPECT_EQ(texture->GetActualWidth(), 8);
  IMaterial* material = materials->FindMaterial("vpk/wall", TEXTURE_GROUP_WORLD);
  ASSERT_FALSE(material->IsErrorMaterial()) << (warnings.empty() ? "" : warnings.front());
  EXPECT_STREQ(material->GetShaderName(), "LightmappedGeneric");
  ASSERT_EQ(material->GetFiles().size(), 1u);
  EXPECT_EQ(material->GetFiles()[0].string(), "vpk:" + vpk.string() + ":materials/vpk/wall.vmt");
  EXPECT_TRUE(warnings.empty());
}

TEST_F(FileSystemLookupTest, PakfileFirstAndPatchAcrossArchives) {
  materials->AddSearchPath(WriteGameVpk().string());
  test::SaveBytes(File("vpk/wall.vmt"), {});  // a loose (empty, broken) copy in the game folder, listed first: the pakfile must beat it
  test::VtfSpec spec;
  const std::vector<std::byte> vtf = test::WriteVtf(spec, Pixels(16, 10));
  const std::string patch = "patch { include \"materials/vpk/wall.vmt\" insert { \"$envmap\" \"env_cubemap\" } }";
  const std::vector<std::byte> patch_bytes(reinterpret_cast<const std::byte*>(patch.data()), reinterpret_cast<const std::byte*>(patch.data() + patch.size()));
  const std::string wall = "\"UnlitGeneric\" { \"$basetexture\" \"maps/x/pak\" }";
  const std::vector<std::byte> wall_bytes(reinterpret_cast<const std::byte*>(wall.data()), reinterpret_cast<const std::byte*>(wall.data() + wall.size()));
  const std::vector<ZipInput> files = {{"materials/maps/x/pak.vtf", vtf}, {"materials/maps/x/patched.vmt", patch_bytes},
                                       {"Materials/VPK/Wall.vmt", wall_bytes}};
  std::vector<std::byte> zip;
  ASSERT_EQ(BuildZip(files, ZipCompression::kStore, zip), "");
  ASSERT_EQ(materials->GetFileSystem().AddPakfile(zip, "maps/x.bsp"), "");

  ITexture* texture = materials->FindTexture("maps/x/pak", TEXTURE_GROUP_WORLD);
  ASSERT_FALSE(texture->IsError());
  EXPECT_EQ(texture->GetActualWidth(), 4);
  IMaterial* wall_material = materials->FindMaterial("vpk/wall", TEXTURE_GROUP_WORLD);
  ASSERT_FALSE(wall_material->IsErrorMaterial()) << (warnings.empty() ? "" : warnings.front());
  EXPECT_STREQ(wall_material->GetShaderName(), "UnlitGeneric");  // the pakfile's, not the VPK's or the loose file
  EXPECT_EQ(wall_material->GetFiles().at(0).string(), "pak:maps/x.bsp:Materials/VPK/Wall.vmt");
  IMaterial* patched = materials->FindMaterial("maps/x/patched", TEXTURE_GROUP_WORLD);
  ASSERT_FALSE(patched->IsErrorMaterial()) << (warnings.empty() ? "" : warnings.front());
  ASSERT_EQ(patched->GetFiles().size(), 2u);
  EXPECT_EQ(patched->GetFiles()[0].string(), "pak:maps/x.bsp:materials/maps/x/patched.vmt");
  EXPECT_EQ(patched->GetFiles()[1].string(), "pak:maps/x.bsp:Materials/VPK/Wall.vmt");
}

TEST_F(FileSystemLookupTest, BrokenVpkEntryIsOneLocatedWarning) {
  const auto vpk = WriteGameVpk();
  const auto archive = vpk.parent_path() / (game.filename().string() + "_misc_000.vpk");
  std::filesystem::resize_file(archive, 100);  // the VTF's archive bytes cut short
  materials->AddSearchPath(vpk.string());
  EXPECT_TRUE(materials->FindTexture("vpk/wall", TEXTURE_GROUP_WORLD)->IsError());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("entry 'materials/vpk/wall.vtf': " + archive.string() + ": range 0+"), std::string::npos) << warnings[0];
  materials->AddSearchPath((game.parent_path() / "none_dir.vpk").string());
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[1].find("none_dir.vpk: cannot open the VPK"), std::string::npos) << warnings[1];
}

}  // namespace
}  // namespace p9
