// The whole path from a map to pictures, for `parallax9 render` and `tradeoff`: compile the VMF
// and build its cubemaps into a cache directory when they are stale, then open a device, the
// material system with stdshaders, and the scene, and render views of it.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/camera.h"
#include "engine/scene.h"
#include "shaderapi/trace.h"
#include "texturepack/layout.h"

namespace p9 {

struct RenderSetup {
  std::filesystem::path input;                // MAP.vmf, MAP.bsp, or a compile output folder (maps/<map>.json)
  std::vector<std::filesystem::path> games;   // content directories
  std::filesystem::path cache;                // where a VMF is compiled and its cubemaps built
  int cubemap_size = 0;                       // > 0 overrides every sample's face size
  GeometryPrecision precision = GeometryPrecision::kRGBA32F;
  bool queued = false;                        // draw through the queued (render-thread) shader API
  // MAP.bsp: build the cubemaps with parallax9's buildcubemaps into `cache` and draw with those
  // instead of the ones baked into the pakfile (which may be VBSP's black placeholders).
  bool rebuild_cubemaps = false;
  std::function<void(const std::string&)> progress;
};

// What a render writes (MaterialViewState::output_mode): the picture, or one of the analysis
// buffers the accuracy tools read back (alpha = 1 where a surface reflects a cubemap).
enum class RenderOutput : int { kColor = 0, kReflection = 1, kWorldPosition = 2, kWorldNormal = 3, kSampleOrigin = 4 };

// The render-target format Renderer::Render draws `output` into (and reads back).
ImageFormat ColorTargetFormat(RenderOutput output);

struct RenderedView {
  Image image;                     // linear colour, top row first
  std::vector<DrawRecord> trace;   // per device draw (when traced)
  std::vector<SceneDraw> draws;    // what each device draw was for, same order
};

// The tonemap scale the LDR output applies (docs/output.md). Source's env_tonemap_controller has no
// key for it: the scale is set through its SetTonemapScale input (which sets mat_hdr_tonemapscale),
// so a static render honours the input when a logic_auto fires it at map spawn (OnMapSpawn or
// OnNewGame), the connection naming the controller's targetname; otherwise 1.
struct Tonemap {
  float scale = 1.0f;
  std::string source = "default";  // or the connection it came from
};
// The map's tonemap; a SetTonemapScale whose parameter is not a finite number >= 0 is a warning and ignored.
Tonemap MapTonemap(const VmfMap& map, Diagnostics& diagnostics);

class Renderer {
 public:
  // Compiles and builds cubemaps as needed (progress reported), then loads the scene; a BSP is
  // loaded as VBSP compiled it, with its pakfile's cubemaps and patched materials (docs/bsp.md).
  // Errors are reported to `diagnostics` and give nullptr.
  [[nodiscard]] static std::unique_ptr<Renderer> Open(const RenderSetup& setup, Diagnostics& diagnostics);
  ~Renderer();

  Scene& GetScene();
  const std::filesystem::path& CompiledDir() const;
  // Renders `camera` (its width and height are the image size) with every sample in its own mode,
  // or forced to `mode` where the data allows (messages for samples that keep theirs go to
  // `notes`).
  // Analysis outputs render into an RGBA32F target (colour into RGBA16F).
  RenderedView Render(const Camera& camera, std::optional<ParallaxMode> mode, bool trace, std::vector<std::string>* notes = nullptr,
                      RenderOutput output = RenderOutput::kColor);
  IShaderAPI& Device();
  // The map's tonemap (MapTonemap, found at Open).
  const Tonemap& GetTonemap() const;
  // Errors and warnings reported after Open (the device's, the material system's), in order.
  const Diagnostics& Messages() const;

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// A stamp of everything a compile and cubemap build depend on: the map's bytes, the game
// directories, the VMT files its materials resolve to, the options, the tool's version and its
// build (BuildBinariesStamp of the loaded libraries).
// MAP.bsp (any case), which Renderer::Open loads as compiled rather than compiling it.
bool IsBspPath(const std::filesystem::path& path);

// `binaries` is the build's own part (LoadedBuildStamp).
std::string LoadedBuildStamp();
std::string BuildStamp(const std::filesystem::path& vmf, const RenderSetup& setup, const std::string& binaries = LoadedBuildStamp());

// The part of the stamp that is the build itself: every library file the drawing depends on in
// `lib_dir` (libp9_engine.so, libp9_stdshaders.so and its combo archives in p9_stdshaders/) as
// "name:size:hash;" in name order, so a rebuilt light model or shader library never reuses
// cubemaps an earlier build baked. Missing files are left out. LoadedBuildStamp is it for the folder
// this library was loaded from, computed once per process.
std::string BuildBinariesStamp(const std::filesystem::path& lib_dir);

}  // namespace p9
