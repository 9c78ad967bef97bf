#include "engine/renderer.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>

#include <algorithm>
#include <cctype>

#include "engine/bsplighting.h"
#include "engine/bspmap.h"
#include "engine/buildcubemaps.h"
#include "vbsp/mapcompile.h"
#include "engine/mapload.h"
#include "engine/sky.h"
#include "materialsystem/vmt.h"
#include "shaderapi/queuedshaderapi.h"
#include "tier1/atomicfile.h"
#include "tier1/strtools.h"

namespace p9 {
namespace {

constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;

void Mix(std::uint64_t& h, std::string_view bytes) {
  for (char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * kFnvPrime;
  h = (h ^ 0xff) * kFnvPrime;  // separator, so ("ab", "c") != ("a", "bc")
}

std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return {};
  std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(in.tellg(), 0)), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));  // one read, no stream copy (the stamp reads libraries)
  bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return bytes;
}

// An exclusive lock on a cache directory (flock(2) on DIR/.lock) for the life of the object, so two
// processes rendering the same map never build into, or read from, a half-written cache.
class CacheLock {
 public:
  CacheLock() = default;
  ~CacheLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
  }
  CacheLock(const CacheLock&) = delete;
  CacheLock& operator=(const CacheLock&) = delete;

  // Makes `dir` and takes the lock, waiting for another holder. False when it cannot be taken,
  // with an error naming the folder or the lock file and the reason (errno's text): rendering
  // unlocked could read a cache another process is half-way through writing.
  [[nodiscard]] bool Take(const std::filesystem::path& dir, Diagnostics& diagnostics) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
      diagnostics.Error({dir.string(), 0, 0}, "cannot create the cache folder: " + ec.message());
      return false;
    }
    const std::filesystem::path path = dir / ".lock";
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
      diagnostics.Error({path.string(), 0, 0}, std::string("cannot open the cache lock: ") + std::strerror(errno));
      return false;
    }
    int locked = 0;
    while ((locked = ::flock(fd_, LOCK_EX)) != 0 && errno == EINTR) {
    }
    if (locked != 0) {
      diagnostics.Error({path.string(), 0, 0}, std::string("cannot lock the cache: ") + std::strerror(errno));
      return false;
    }
    return true;
  }

 private:
  int fd_ = -1;
};

void Note(const RenderSetup& setup, const std::string& line) {
  if (setup.progress) setup.progress(line);
}

}  // namespace

std::string BuildBinariesStamp(const std::filesystem::path& lib_dir) {
  std::vector<std::filesystem::path> files = {lib_dir / "libp9_engine.so", lib_dir / "libp9_stdshaders.so"};
  std::error_code ec;
  for (std::filesystem::recursive_directory_iterator it(lib_dir / "p9_stdshaders", ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec)) files.push_back(it->path());
  std::sort(files.begin() + 2, files.end());
  std::string out;
  for (const std::filesystem::path& f : files) {
    if (!std::filesystem::is_regular_file(f, ec)) continue;
    const std::string bytes = ReadAll(f);
    // std::hash's bytes hash (libstdc++'s, not instrumented by the sanitizers): fast on megabytes.
    out += std::filesystem::relative(f, lib_dir, ec).string() + ":" + std::to_string(bytes.size()) + ":" +
           std::to_string(std::hash<std::string_view>{}(bytes)) + ";";
  }
  return out;
}

// The folder libp9_engine.so was loaded from (dladdr on one of its functions).
std::string LoadedBuildStamp() {
  static const std::string stamp = [] {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&BuildBinariesStamp), &info) == 0 || info.dli_fname == nullptr) return std::string();
    std::error_code ec;
    const std::filesystem::path lib = std::filesystem::canonical(info.dli_fname, ec);
    return ec ? std::string() : BuildBinariesStamp(lib.parent_path());
  }();
  return stamp;
}

std::string BuildStamp(const std::filesystem::path& vmf, const RenderSetup& setup, const std::string& binaries) {
  std::uint64_t h = kFnvOffset;
  Mix(h, P9_ENGINE_VERSION);
  Mix(h, binaries);
  Mix(h, std::to_string(kCompiledMapVersion));
  const std::string map_text = ReadAll(vmf);
  Mix(h, map_text);
  for (const auto& game : setup.games) Mix(h, std::filesystem::absolute(game).string());
  Mix(h, std::to_string(setup.cubemap_size) + "/" + std::to_string(static_cast<int>(setup.precision)));
  Diagnostics ignored;
  if (const auto map = LoadVmfFromBuffer(vmf.string(), map_text, ignored)) {
    FileSystem files;
    for (const auto& game : setup.games) (void)files.AddGame(game, ignored);  // a bad gameinfo is reported by the compile
    auto material_files = [&](const VmfEntity& e) {
      for (const VmfSolid& solid : e.solids)
        for (const VmfSide& side : solid.sides)
          if (const FileData data = files.ReadFile("materials/" + NormalizeMaterialName(side.material) + ".vmt"); data.Ok()) Mix(h, std::string(data.Text()));
    };
    material_files(map->world);
    for (const VmfEntity& e : map->entities) material_files(e);
  }
  char text[24];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

struct Renderer::Impl {
  std::filesystem::path vmf, compiled;
  bool build_cubemaps = false;
  std::string stamp;  // the cache's build.stamp, written after a build (VMF inputs)
  std::unique_ptr<IShaderAPI> api;
  std::unique_ptr<IMaterialSystem> materials;
  std::unique_ptr<Scene> scene;
  // What the device and the material system report after the open (Renderer::Messages): the
  // caller's Diagnostics is only promised to live through Open.
  Diagnostics messages;
  Tonemap tonemap;
  // The view's render target and depth, kept between frames of the same size and format (making
  // them is not part of a frame's cost).
  ShaderAPITextureHandle_t color = INVALID_SHADERAPI_TEXTURE_HANDLE, depth = INVALID_SHADERAPI_TEXTURE_HANDLE;
  int width = 0, height = 0;
  ImageFormat format = ImageFormat::kRGBA8;

  [[nodiscard]] bool PrepareVmf(const RenderSetup& setup, Diagnostics& diagnostics);
  [[nodiscard]] bool OpenDevice(const RenderSetup& setup, Diagnostics& diagnostics);
  [[nodiscard]] bool LoadBsp(const RenderSetup& setup, Diagnostics& diagnostics);

  void Targets(int w, int h, ImageFormat f) {
    if (color != INVALID_SHADERAPI_TEXTURE_HANDLE && w == width && h == height && f == format) return;
    ReleaseTargets();
    color = api->CreateTexture({"_rt_view", TextureType::k2D, f, w, h, 1, true});
    depth = api->CreateTexture({"_rt_view_depth", TextureType::k2D, ImageFormat::kDepth24, w, h, 1, true});
    width = w, height = h, format = f;
  }
  void ReleaseTargets() {
    for (ShaderAPITextureHandle_t t : {color, depth})
      if (t != INVALID_SHADERAPI_TEXTURE_HANDLE) api->DeleteTexture(t);
    color = depth = INVALID_SHADERAPI_TEXTURE_HANDLE;
  }
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() {
  if (!impl_) return;
  if (impl_->api) impl_->ReleaseTargets();
  impl_->scene.reset();  // before the material system and device it draws with
  impl_->materials.reset();
  impl_->api.reset();
}

Scene& Renderer::GetScene() { return *impl_->scene; }
const std::filesystem::path& Renderer::CompiledDir() const { return impl_->compiled; }

bool IsBspPath(const std::filesystem::path& path) {
  return EqualsIgnoreCase(path.extension().string(), ".bsp");
}

// A VMF (compiled into the cache when stale) or a compile output folder: sets the VMF and compile
// folder to load, and whether the cubemaps must be built (and the stamp to write after).
bool Renderer::Impl::PrepareVmf(const RenderSetup& setup, Diagnostics& diagnostics) {
  if (std::filesystem::is_directory(setup.input)) {
    compiled = setup.input;
    const auto source = CompiledMapSource(setup.input, diagnostics);
    if (!source) return false;
    vmf = *source;
    // A compile output without cubemaps yet (`parallax9 compile` only): build them there.
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(setup.input / "cubemaps", ec))
      if (entry.path().extension() == ".vpd" && !std::filesystem::exists(std::filesystem::path(entry.path()).replace_extension(".exr")))
        build_cubemaps = true;
    return true;
  }
  vmf = setup.input;
  compiled = setup.cache;
  stamp = BuildStamp(setup.input, setup);
  if (ReadAll(setup.cache / "build.stamp") == stamp) {
    Note(setup, "using the compiled map and cubemaps in " + setup.cache.string() + " (up to date)");
    return true;
  }
  Note(setup, "compiling " + setup.input.string() + " into " + setup.cache.string());
  const auto map = LoadVmf(setup.input, diagnostics);
  if (!map) return false;
  CompileOptions options{setup.games, setup.precision};
  const CompiledMap compiled_map = CompileMap(*map, options, diagnostics);
  if (const std::string e = WriteCompiledMap(compiled_map, setup.cache); !e.empty()) {
    diagnostics.Error({setup.cache.string(), 0, 0}, e);
    return false;
  }
  build_cubemaps = true;
  return true;
}

bool Renderer::Impl::OpenDevice(const RenderSetup& setup, Diagnostics& diagnostics) {
  api = setup.queued ? CreateQueuedShaderAPI([] { return CreateShaderAPIOSMesa(); }) : CreateShaderAPIOSMesa();
  api->SetErrorHandler([&diagnostics](std::string_view m) { diagnostics.Error({"shaderapi", 0, 0}, std::string(m)); });
  materials = CreateMaterialSystem(*api);
  // Before buildcubemaps has run, every sample's cubemap is missing by design: not worth a warning.
  materials->SetWarningHandler([&diagnostics, quiet = build_cubemaps](std::string_view m) {
    if (quiet && m.find("(" + std::string(TEXTURE_GROUP_CUBE_MAP) + ") not found") != std::string_view::npos) return;
    diagnostics.Warning({"materialsystem", 0, 0}, std::string(m));
  });
  if (std::string error; !materials->LoadShaderLibrary("stdshaders", &error)) {
    diagnostics.Error({"stdshaders", 0, 0}, error);
    return false;
  }
  return true;
}

// MAP.bsp as VBSP compiled it: the pakfile's cubemaps, or parallax9's own with --rebuild-cubemaps.
bool Renderer::Impl::LoadBsp(const RenderSetup& setup, Diagnostics& diagnostics) {
  auto bsp = ReadBspMap(setup.input, diagnostics);
  if (!bsp) return false;
  compiled = setup.cache;
  build_cubemaps = setup.rebuild_cubemaps;
  if (!OpenDevice(setup, diagnostics)) return false;
  for (const auto& game : setup.games)
    if (!materials->GetFileSystem().AddGame(game, diagnostics)) return false;
  if (const std::vector<std::string> placeholders = PlaceholderCubemaps(*bsp); !placeholders.empty() && !setup.rebuild_cubemaps) {
    std::string names;
    for (const std::string& n : placeholders) names += (names.empty() ? "" : ", ") + n;
    diagnostics.Warning({setup.input.string(), 0, 0}, std::to_string(placeholders.size()) + " of " + std::to_string(bsp->cubemaps.size()) +
                                                         " baked cubemaps are VBSP's black placeholders (buildcubemaps never ran): " + names +
                                                         "; --rebuild-cubemaps builds them with parallax9's buildcubemaps");
  }
  BspLoadOptions options;
  if (setup.rebuild_cubemaps) options.rebuilt = setup.cache;
  auto source = LoadBspMapSource(*bsp, options, *materials, diagnostics);
  if (!source) return false;
  // Which of the map's lumps light it (HDR first, docs/bsp.md "Baked lighting").
  const BspLightingSummary lit = SummarizeBspLighting(bsp->file);
  Note(setup, lit.source == BspLightingSource::kNone
                  ? std::string("the map has no lightmaps: its faces are drawn fullbright")
                  : "world lit by the map's " + std::string(lit.source == BspLightingSource::kHdr ? "HDR" : "LDR") + " lightmaps (" +
                        std::to_string(lit.faces_lit) + " faces)");
  scene = Scene::FromSource(std::move(*source), *materials, *api, diagnostics);
  return scene != nullptr;
}

std::unique_ptr<Renderer> Renderer::Open(const RenderSetup& setup, Diagnostics& diagnostics) {
  auto impl = std::make_unique<Impl>();
  const bool bsp = IsBspPath(setup.input);
  CacheLock lock;
  if (!lock.Take(std::filesystem::is_directory(setup.input) ? setup.input : setup.cache, diagnostics)) return nullptr;
  if (bsp) {
    if (!impl->LoadBsp(setup, diagnostics)) return nullptr;
  } else {
    if (!impl->PrepareVmf(setup, diagnostics) || !impl->OpenDevice(setup, diagnostics)) return nullptr;
    impl->scene = Scene::Load(impl->vmf, {setup.games, impl->compiled}, *impl->materials, *impl->api, diagnostics);
    if (!impl->scene) return nullptr;
  }
  if (impl->build_cubemaps) {
    Note(setup, "building cubemaps (2 passes)");
    BuildCubemapsOptions options;
    options.size_override = setup.cubemap_size;
    options.progress = [&](const std::string& s) { Note(setup, "  " + s); };
    if (const std::string e = BuildCubemaps(*impl->scene, *impl->api, impl->compiled, options); !e.empty()) {
      diagnostics.Error({impl->compiled.string(), 0, 0}, e);
      return nullptr;
    }
    if (!impl->stamp.empty())
      if (const std::string e = WriteFileAtomically(setup.cache / "build.stamp", impl->stamp); !e.empty())
        diagnostics.Warning({setup.cache.string(), 0, 0}, e);
  }
  impl->tonemap = MapTonemap(impl->scene->Map(), diagnostics);
  // From here on the handlers write to the renderer's own list: they used to keep writing to the
  // caller's `diagnostics`, which frame_bench, render_bench and the tests' fixtures let go out of
  // scope while the renderer drew on (a device error then wrote to a dead object).
  Impl* self = impl.get();
  impl->api->SetErrorHandler([self](std::string_view m) { self->messages.Error({"shaderapi", 0, 0}, std::string(m)); });
  impl->materials->SetWarningHandler([self](std::string_view m) { self->messages.Warning({"materialsystem", 0, 0}, std::string(m)); });
  return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

const Diagnostics& Renderer::Messages() const { return impl_->messages; }

IShaderAPI& Renderer::Device() { return *impl_->api; }
const Tonemap& Renderer::GetTonemap() const { return impl_->tonemap; }

namespace {

// An output "target,input,param,delay,times" (a VMF's connection, or a BSP entity key, whose fields
// newer compilers separate with ESC instead of commas) split into its fields.
std::vector<std::string_view> OutputFields(std::string_view value) {
  std::vector<std::string_view> fields;
  const char separator = value.find('\x1b') != std::string_view::npos ? '\x1b' : ',';
  for (std::size_t start = 0;;) {
    const std::size_t end = value.find(separator, start);
    fields.push_back(value.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) return fields;
    start = end + 1;
  }
}

}  // namespace

Tonemap MapTonemap(const VmfMap& map, Diagnostics& diagnostics) {
  auto is_controller = [&](std::string_view name) {
    for (const VmfEntity& e : map.entities)
      if (EqualsIgnoreCase(e.classname, "env_tonemap_controller") && EqualsIgnoreCase(e.GetOr("targetname", ""), name)) return true;
    return false;
  };
  for (const VmfEntity& e : map.entities) {
    if (!EqualsIgnoreCase(e.classname, "logic_auto")) continue;
    std::vector<VmfKeyValue> outputs = e.connections;  // a VMF's; a BSP keeps outputs as keys
    outputs.insert(outputs.end(), e.keys.begin(), e.keys.end());
    for (const VmfKeyValue& o : outputs) {
      if (!EqualsIgnoreCase(o.key, "OnMapSpawn") && !EqualsIgnoreCase(o.key, "OnNewGame")) continue;
      const std::vector<std::string_view> f = OutputFields(o.value);
      if (f.size() < 3 || !EqualsIgnoreCase(f[1], "SetTonemapScale") || !is_controller(f[0])) continue;
      const std::string what = "logic_auto id " + std::to_string(e.id) + " " + o.key + " " + QuoteForMessage(o.value);
      const auto scale = ParseFiniteNumber(f[2]);
      if (!scale || *scale < 0) {
        diagnostics.Warning({map.file, 0, 0}, what + ": SetTonemapScale parameter " + QuoteForMessage(f[2]) + " is not a number >= 0; ignored");
        continue;
      }
      return {static_cast<float>(*scale), what};
    }
  }
  return {};
}

ImageFormat ColorTargetFormat(RenderOutput output) { return output == RenderOutput::kColor ? ImageFormat::kRGBA16F : ImageFormat::kRGBA32F; }

RenderedView Renderer::Render(const Camera& camera, std::optional<ParallaxMode> mode, bool trace, std::vector<std::string>* notes,
                              RenderOutput output) {
  IShaderAPI& api = *impl_->api;
  api.MakeCurrent();  // another renderer on this thread may have drawn last
  Scene& scene = *impl_->scene;
  if (mode) {
    const std::vector<std::string> kept = scene.ForceMode(*mode);
    if (notes != nullptr) notes->insert(notes->end(), kept.begin(), kept.end());
  } else {
    scene.RestoreModes();
  }
  impl_->Targets(camera.width, camera.height, ColorTargetFormat(output));
  const ShaderAPITextureHandle_t color = impl_->color;
  api.SetRenderTarget(color, 0, impl_->depth);
  api.SetViewport(0, 0, camera.width, camera.height);
  const float clear[4] = {0, 0, 0, output == RenderOutput::kColor ? 1.0f : 0.0f};
  api.ClearBuffers(true, true, clear, 1.0f);
  MaterialViewState view;
  view.output_mode = static_cast<int>(output);
  const auto rows = ViewProjection(camera);
  for (std::size_t r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) view.view_projection[r * 4 + static_cast<std::size_t>(c)] = rows[r][c];
  view.eye_position = {static_cast<float>(camera.origin.x), static_cast<float>(camera.origin.y), static_cast<float>(camera.origin.z)};
  RenderedView out;
  api.EnableTrace(trace);
  scene.Draw(view, &out.draws);
  out.image = api.ReadRenderTarget(color);
  if (trace) out.trace = api.TakeTrace();
  api.EnableTrace(false);
  api.SetRenderTarget(INVALID_SHADERAPI_TEXTURE_HANDLE, 0, INVALID_SHADERAPI_TEXTURE_HANDLE);
  return out;
}

}  // namespace p9
