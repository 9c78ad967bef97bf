// `parallax9 material NAME --game DIR [--game DIR]... [--shaders LIB]... [--json]`: a material as
// its shader will see it, after patches, fallbacks and conditionals. Each --game is mounted as
// Source's -game is: DIR/gameinfo.txt's SearchPaths (loose folders and VPKs) when there is one,
// else DIR itself; every VMT read and every texture the parameters name is shown with the file
// or archive entry it came from.
#include <algorithm>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "command.h"
#include "error_style.h"
#include "filesystem/filesystem.h"
#include "vmf/vmf.h"  // EqualsIgnoreCase
#include "materialsystem/imaterialsystem.h"
#include "materialsystem/vmt.h"

namespace p9::tools {
namespace {


struct MaterialOptions {
  std::string name;
  std::vector<std::string> games;
  std::vector<std::string> libraries{"stdshaders"};
  bool libraries_given = false;
  bool json = false;
};

// Shaders the libraries implement; a missing default library only means "none implemented".
bool ImplementedShaders(const MaterialOptions& o, std::vector<std::string>& names) {
  for (const std::string& library : o.libraries) {
    std::vector<std::string> found;
    std::string error;
    if (!ListLibraryShaders(library, found, error)) {
      if (o.libraries_given) {
        CommandError("material", "--shaders " + QuoteValue(library) + ": " + error);
        return false;
      }
      continue;
    }
    names.insert(names.end(), found.begin(), found.end());
  }
  return true;
}

// Parameters whose value is a texture name (Source's SHADER_PARAM_TYPE_TEXTURE ones the stock
// shaders share); env_cubemap is the map's cubemap, not a file.
constexpr const char* kTextureParams[] = {"$basetexture", "$basetexture2", "$bumpmap", "$bumpmap2", "$normalmap", "$detail",
                                          "$envmap",      "$envmapmask",   "$blendmodulatetexture", "$selfillummask", "$phongexponenttexture"};
constexpr const char* kTextureExtensions[] = {"vtf", "png", "tga", "jpg", "hdr", "exr"};

// (parameter, where its texture's file is, or "not found") for each texture parameter.
std::vector<std::pair<std::string, std::string>> TextureOrigins(const VmtMaterial& m, const FileSystem& fs) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const VmtParam& p : m.params) {
    if (std::find(std::begin(kTextureParams), std::end(kTextureParams), p.key) == std::end(kTextureParams)) continue;
    if (EqualsIgnoreCase(p.value, "env_cubemap")) continue;
    std::string where = "not found";
    for (const char* ext : kTextureExtensions)
      if (const auto found = fs.Find("materials/" + p.value + "." + ext)) {
        where = found->origin;
        break;
      }
    out.emplace_back(p.key, where);
  }
  return out;
}

void PrintText(const MaterialOptions& o, const VmtMaterial& m, const std::string& shader, bool implemented, const FileSystem& fs) {
  std::printf("%s: shader %s (%s)\n", NormalizeMaterialName(o.name).c_str(), shader.c_str(),
              implemented ? "implemented" : "not implemented by the loaded shader libraries");
  std::size_t width = 0;
  for (const VmtParam& p : m.params) width = std::max(width, p.key.size());
  for (const VmtParam& p : m.params) std::printf("  %-*s  %s\n", static_cast<int>(width), p.key.c_str(), p.value.c_str());
  for (const auto& file : m.files) std::printf("  file: %s\n", file.string().c_str());
  for (const auto& [param, where] : TextureOrigins(m, fs)) std::printf("  texture %s: %s\n", param.c_str(), where.c_str());
  for (const std::string& note : m.notes) std::printf("  note: %s\n", note.c_str());
}

int RunMaterial(const MaterialOptions& o) {
  FileSystem fs;
  Diagnostics diagnostics;
  bool mounted = true;
  for (const std::string& game : o.games) mounted = fs.AddGame(game, diagnostics) && mounted;
  const std::optional<VmtMaterial> material = mounted ? LoadVmt(o.name, FileSystemVmtReader(fs), diagnostics) : std::nullopt;
  for (const Diagnostic& d : diagnostics.All()) std::fprintf(stderr, "%s\n", d.ToString().c_str());
  if (!material) return kExitFailed;
  std::vector<std::string> implemented_names;
  if (!ImplementedShaders(o, implemented_names)) return kExitUsage;
  std::string shader = NormalizeShaderName(material->shader);
  bool implemented = false;
  for (const std::string& name : implemented_names)
    if (EqualsIgnoreCase(NormalizeShaderName(name), shader)) {
      implemented = true;
      shader = name;  // the implementing library's spelling is canonical
    }
  if (!o.json) {
    PrintText(o, *material, shader, implemented, fs);
    return kExitOk;
  }
  nlohmann::ordered_json params = nlohmann::ordered_json::object();
  for (const VmtParam& p : material->params) params[p.key] = p.value;
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  for (const auto& file : material->files) files.push_back(file.string());
  nlohmann::ordered_json textures = nlohmann::ordered_json::object();
  for (const auto& [param, where] : TextureOrigins(*material, fs)) textures[param] = where;
  nlohmann::ordered_json out = {{"name", NormalizeMaterialName(o.name)}, {"shader", shader},   {"implemented", implemented},
                                {"params", params},                      {"files", files},     {"proxies", material->proxies},
                                {"notes", material->notes},                {"textures", textures},
                                {"search_paths", fs.SearchPaths()}};
  std::printf("%s\n", out.dump(2).c_str());
  return kExitOk;
}

const bool registered = RegisterCommand({[](CLI::App& app) {
  auto* sub = app.add_subcommand("material", "Show a material's shader and parameters after patches and fallbacks (dxlevel 95)");
  auto o = std::make_shared<MaterialOptions>();
  sub->add_option("name", o->name, "Material name, e.g. dev/dev_measuregeneric01b (case and slashes as Hammer writes them)")->required();
  sub->add_option("--game", o->games, "Game folder: its gameinfo.txt SearchPaths (folders and VPKs), else the folder itself (repeatable; earlier ones win)")->required()->check(CLI::ExistingDirectory);
  auto* shaders = sub->add_option("--shaders", o->libraries, "Shader library (name or path) deciding \"implemented\" (default: stdshaders)");
  sub->add_flag("--json", o->json, "Machine-readable output");
  return std::function<int()>([o, shaders] {
    o->libraries_given = shaders->count() > 0;
    return RunMaterial(*o);
  });
}});

}  // namespace
}  // namespace p9::tools
