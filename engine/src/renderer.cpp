#include "engine/renderer.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "engine/buildcubemaps.h"
#include "vbsp/mapcompile.h"
#include "engine/mapload.h"
#include "materialsystem/vmt.h"
#include "shaderapi/queuedshaderapi.h"
#include "tier1/atomicfile.h"

namespace p9 {
namespace {

constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;
constexpr std::uint64_t kFnvPrime = 1099511628211ull;

void Mix(std::uint64_t& h, std::string_view bytes) {
  for (char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * kFnvPrime;
  h = (h ^ 0xff) * kFnvPrime;  // separator, so ("ab", "c") != ("a", "bc")
}

std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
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

}  // namespace

std::string BuildStamp(const std::filesystem::path& vmf, const RenderSetup& setup) {
  std::uint64_t h = kFnvOffset;
  Mix(h, P9_ENGINE_VERSION);
  Mix(h, std::to_string(kCompiledMapVersion));
  const std::string map_text = ReadAll(vmf);
  Mix(h, map_text);
  for (const auto& game : setup.games) Mix(h, std::filesystem::absolute(game).string());
  Mix(h, std::to_string(setup.cubemap_size) + "/" + std::to_string(static_cast<int>(setup.precision)));
  Diagnostics ignored;
  if (const auto map = LoadVmfFromBuffer(vmf.string(), map_text, ignored)) {
    const VmtFileResolver resolve = GameDirectoryResolver(setup.games);
    auto material_files = [&](const VmfEntity& e) {
      for (const VmfSolid& solid : e.solids)
        for (const VmfSide& side : solid.sides)
          if (auto path = resolve(NormalizeMaterialName(side.material))) Mix(h, ReadAll(*path));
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
  std::unique_ptr<IShaderAPI> api;
  std::unique_ptr<IMaterialSystem> materials;
  std::unique_ptr<Scene> scene;
  // The view's render target and depth, kept between frames of the same size and format (making
  // them is not part of a frame's cost).
  ShaderAPITextureHandle_t color = INVALID_SHADERAPI_TEXTURE_HANDLE, depth = INVALID_SHADERAPI_TEXTURE_HANDLE;
  int width = 0, height = 0;
  ImageFormat format = ImageFormat::kRGBA8;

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

std::unique_ptr<Renderer> Renderer::Open(const RenderSetup& setup, Diagnostics& diagnostics) {
  auto impl = std::make_unique<Impl>();
  const auto note = [&](const std::string& s) {
    if (setup.progress) setup.progress(s);
  };
  bool build_cubemaps = false;
  std::string stamp;
  CacheLock lock;
  if (!lock.Take(std::filesystem::is_directory(setup.input) ? setup.input : setup.cache, diagnostics)) return nullptr;
  if (std::filesystem::is_directory(setup.input)) {
    impl->compiled = setup.input;
    const auto source = CompiledMapSource(setup.input, diagnostics);
    if (!source) return nullptr;
    impl->vmf = *source;
    // A compile output without cubemaps yet (`parallax9 compile` only): build them there.
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(setup.input / "cubemaps", ec))
      if (entry.path().extension() == ".vpd" && !std::filesystem::exists(std::filesystem::path(entry.path()).replace_extension(".exr")))
        build_cubemaps = true;
  } else {
    impl->vmf = setup.input;
    impl->compiled = setup.cache;
    stamp = BuildStamp(setup.input, setup);
    if (ReadAll(setup.cache / "build.stamp") != stamp) {
      note("compiling " + setup.input.string() + " into " + setup.cache.string());
      const auto map = LoadVmf(setup.input, diagnostics);
      if (!map) return nullptr;
      CompileOptions options{setup.games, setup.precision};
      const CompiledMap compiled = CompileMap(*map, options, diagnostics);
      if (const std::string e = WriteCompiledMap(compiled, setup.cache); !e.empty()) {
        diagnostics.Error({setup.cache.string(), 0, 0}, e);
        return nullptr;
      }
      build_cubemaps = true;
    } else {
      note("using the compiled map and cubemaps in " + setup.cache.string() + " (up to date)");
    }
  }
  impl->api = setup.queued ? CreateQueuedShaderAPI([] { return CreateShaderAPIOSMesa(); }) : CreateShaderAPIOSMesa();
  impl->api->SetErrorHandler([&diagnostics](std::string_view m) { diagnostics.Error({"shaderapi", 0, 0}, std::string(m)); });
  impl->materials = CreateMaterialSystem(*impl->api);
  // Before buildcubemaps has run, every sample's cubemap is missing by design: not worth a warning.
  impl->materials->SetWarningHandler([&diagnostics, build_cubemaps](std::string_view m) {
    if (build_cubemaps && m.find("(" + std::string(TEXTURE_GROUP_CUBE_MAP) + ") not found") != std::string_view::npos) return;
    diagnostics.Warning({"materialsystem", 0, 0}, std::string(m));
  });
  if (std::string error; !impl->materials->LoadShaderLibrary("stdshaders", &error)) {
    diagnostics.Error({"stdshaders", 0, 0}, error);
    return nullptr;
  }
  impl->scene = Scene::Load(impl->vmf, {setup.games, impl->compiled}, *impl->materials, *impl->api, diagnostics);
  if (!impl->scene) return nullptr;
  if (build_cubemaps) {
    note("building cubemaps (2 passes)");
    BuildCubemapsOptions options;
    options.size_override = setup.cubemap_size;
    options.progress = [&](const std::string& s) { note("  " + s); };
    if (const std::string e = BuildCubemaps(*impl->scene, *impl->api, impl->compiled, options); !e.empty()) {
      diagnostics.Error({impl->compiled.string(), 0, 0}, e);
      return nullptr;
    }
    if (!stamp.empty())
      if (const std::string e = WriteFileAtomically(setup.cache / "build.stamp", stamp); !e.empty())
        diagnostics.Warning({setup.cache.string(), 0, 0}, e);
  }
  return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

IShaderAPI& Renderer::Device() { return *impl_->api; }

RenderedView Renderer::Render(const Camera& camera, std::optional<ParallaxMode> mode, bool trace, std::vector<std::string>* notes,
                              RenderOutput output) {
  IShaderAPI& api = *impl_->api;
  Scene& scene = *impl_->scene;
  if (mode) {
    const std::vector<std::string> kept = scene.ForceMode(*mode);
    if (notes != nullptr) notes->insert(notes->end(), kept.begin(), kept.end());
  } else {
    scene.RestoreModes();
  }
  impl_->Targets(camera.width, camera.height, output == RenderOutput::kColor ? ImageFormat::kRGBA16F : ImageFormat::kRGBA32F);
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
