// A recording IShaderAPI for CPU-only tests and benchmarks (no GL): every call is appended to a
// log as one readable line, register files and bindings are tracked as the real device does, and
// Draw produces DrawRecords for TakeTrace. Reusable by any test: include "fake_shaderapi.h" with
// tests/commandbuffer on the include path.
//
// Like the OSMesa device it checks ranges (reporting and ignoring an out-of-range write as a
// whole), plays command buffers through RunCommandBuffer / RunInstanceCommandBuffer and skips the
// draw after a failed buffer. It also remembers the thread that created it and counts calls from
// any other thread, so queued-mode tests can prove the device stayed on the render thread.
#pragma once

#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "shaderapi/commandbuffer.h"
#include "shaderapi/ishaderapi.h"

namespace p9::testing {

using CallLog = std::vector<std::string>;

inline std::string FormatFloat(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", static_cast<double>(value));
  return text;
}

class FakeShaderAPI final : public IShaderAPI {
 public:
  // `log` may be shared with the test so it outlives the device (e.g. inside a queued API).
  explicit FakeShaderAPI(std::shared_ptr<CallLog> log = std::make_shared<CallLog>()) : log_(std::move(log)) {}

  const CallLog& Calls() const { return *log_; }
  std::shared_ptr<CallLog> SharedLog() const { return log_; }
  void ClearCalls() { log_->clear(); }
  int WrongThreadCalls() const { return wrong_thread_calls_; }
  std::thread::id Owner() const { return owner_; }  // the thread that created the device
  bool record_calls = true;  // false: state and traces are still tracked, the log is not (benchmarks)

  // --- IShaderDynamicAPI ---------------------------------------------------------------------
  void SetVertexShaderConstant(int first, const float* data, int count) override {
    Registers("SetVertexShaderConstant", 'c', vs_float_, kVertexFloatConstants, 4, first, data, count);
  }
  void SetPixelShaderConstant(int first, const float* data, int count) override {
    Registers("SetPixelShaderConstant", 'c', ps_float_, kPixelFloatConstants, 4, first, data, count);
  }
  void SetIntegerVertexShaderConstant(int first, const int* data, int count) override {
    Registers("SetIntegerVertexShaderConstant", 'i', vs_int_, kIntConstants, 4, first, data, count);
  }
  void SetIntegerPixelShaderConstant(int first, const int* data, int count) override {
    Registers("SetIntegerPixelShaderConstant", 'i', ps_int_, kIntConstants, 4, first, data, count);
  }
  void SetBooleanVertexShaderConstant(int first, const int* data, int count) override {
    Registers("SetBooleanVertexShaderConstant", 'b', vs_bool_, kBoolConstants, 1, first, data, count);
  }
  void SetBooleanPixelShaderConstant(int first, const int* data, int count) override {
    Registers("SetBooleanPixelShaderConstant", 'b', ps_bool_, kBoolConstants, 1, first, data, count);
  }
  void BindTexture(Sampler_t stage, ShaderAPITextureHandle_t texture) override {
    Log([&] { return std::string("BindTexture(s" + std::to_string(stage) + ", " + TextureName(texture) + ")"); });
    if (stage < 0 || stage >= kPixelSamplers) return ReportError("BindTexture: sampler " + std::to_string(stage) + " out of range");
    ps_textures_[stage] = texture;
  }
  void BindVertexTexture(VertexTextureSampler_t stage, ShaderAPITextureHandle_t texture) override {
    Log([&] { return std::string("BindVertexTexture(s" + std::to_string(stage) + ", " + TextureName(texture) + ")"); });
    if (stage < 0 || stage >= kVertexSamplers) return ReportError("BindVertexTexture: sampler out of range");
    vs_textures_[stage] = texture;
  }
  void SetVertexShaderIndex(int index) override {
    Log([&] { return std::string("SetVertexShaderIndex(" + std::to_string(index) + ")"); });
    vs_dynamic_ = index;
  }
  void SetPixelShaderIndex(int index) override {
    Log([&] { return std::string("SetPixelShaderIndex(" + std::to_string(index) + ")"); });
    ps_dynamic_ = index;
  }
  bool ExecuteCommandBuffer(const CommandBuffer& buffer) override {
    Log([&] { return std::string("ExecuteCommandBuffer(" + std::to_string(buffer.Size()) + " bytes)"); });
    const bool ok = RunCommandBuffer(buffer, *this);
    if (!ok) skip_next_draw_ = true;
    return ok;
  }
  bool ExecuteInstanceCommandBuffer(const CommandBuffer& buffer, const InstanceContext& instance) override {
    Log([&] { return std::string("ExecuteInstanceCommandBuffer(" + std::to_string(buffer.Size()) + " bytes, env " + TextureName(instance.env_cubemap) +
        ", " + std::to_string(instance.extension.size()) + " extension bytes)"); });
    const bool ok = RunInstanceCommandBuffer(buffer, instance, *this);
    if (!ok) skip_next_draw_ = true;
    return ok;
  }
  void ReportError(std::string_view message) override {
    CheckThread();
    ++errors_;
    log_->push_back("ReportError(" + std::string(message) + ")");
    if (handler_) handler_(message);
  }

  // --- IShaderAPI ----------------------------------------------------------------------------
  ShaderAPITextureHandle_t CreateTexture(const TextureDesc& desc) override {
    const auto handle = static_cast<ShaderAPITextureHandle_t>(textures_.size() + 1);
    textures_[handle] = desc;
    Log([&] { return std::string("CreateTexture(" + desc.name + ") -> " + std::to_string(handle)); });
    return handle;
  }
  void UploadTexture(ShaderAPITextureHandle_t texture, int face, int mip, const Image& image) override {
    Log([&] { return std::string("UploadTexture(" + TextureName(texture) + ", face " + std::to_string(face) + ", mip " + std::to_string(mip) + ", " +
        std::to_string(image.width) + "x" + std::to_string(image.height) + ")"); });
  }
  void UploadCompressedTexture(ShaderAPITextureHandle_t texture, int face, int mip, std::uint32_t format,
                               std::span<const std::byte> blocks, int width, int height) override {
    Log([&] { return std::string("UploadCompressedTexture(" + TextureName(texture) + ", face " + std::to_string(face) + ", mip " + std::to_string(mip) +
        ", format " + std::to_string(format) + ", " + std::to_string(blocks.size()) + " bytes, " + std::to_string(width) +
        "x" + std::to_string(height) + ")"); });
  }
  void DeleteTexture(ShaderAPITextureHandle_t texture) override {
    Log([&] { return std::string("DeleteTexture(" + TextureName(texture) + ")"); });
    textures_.erase(texture);
  }
  ShaderHandle CreateShader(const ShaderDesc& desc) override {
    shaders_.push_back(desc);
    Log([&] { return std::string("CreateShader(" + desc.name + ") -> " + std::to_string(shaders_.size())); });
    return static_cast<ShaderHandle>(shaders_.size());
  }
  MeshHandle CreateMesh(const MeshDesc& desc) override {
    meshes_.push_back(desc);
    Log([&] { return std::string("CreateMesh(" + std::to_string(desc.vertices.size()) + " floats) -> " + std::to_string(meshes_.size())); });
    return static_cast<MeshHandle>(meshes_.size());
  }
  void SetShadowState(const ShadowState& state) override {
    Log([&] { return std::string("SetShadowState(" + std::to_string(HashOf(state)) + ")"); });
    shadow_ = state;
  }
  void SetSamplerState(Sampler_t stage, const SamplerState& state) override {
    Log([&] { return std::string("SetSamplerState(s" + std::to_string(stage) + ", srgb " + std::to_string(state.srgb_read) + ")"); });
  }
  void SetVertexShader(ShaderHandle shader) override {
    Log([&] { return std::string("SetVertexShader(" + std::to_string(shader) + ")"); });
    vs_ = shader;
  }
  void SetPixelShader(ShaderHandle shader) override {
    Log([&] { return std::string("SetPixelShader(" + std::to_string(shader) + ")"); });
    ps_ = shader;
  }
  void SetRenderTarget(ShaderAPITextureHandle_t color, int face, ShaderAPITextureHandle_t depth) override {
    Log([&] { return std::string("SetRenderTarget(" + TextureName(color) + ", " + std::to_string(face) + ", " + TextureName(depth) + ")"); });
  }
  void SetViewport(int x, int y, int width, int height) override {
    Log([&] { return std::string("SetViewport(" + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(width) + ", " +
        std::to_string(height) + ")"); });
  }
  void ClearBuffers(bool color, bool depth, const float rgba[4], float z) override {
    std::string c = rgba ? FormatFloat(rgba[0]) + " " + FormatFloat(rgba[1]) + " " + FormatFloat(rgba[2]) + " " + FormatFloat(rgba[3]) : "null";
    Log([&] { return std::string("ClearBuffers(" + std::to_string(color) + ", " + std::to_string(depth) + ", " + c + ", " + FormatFloat(z) + ")"); });
  }
  void Draw(MeshHandle mesh, int first, int count) override {
    Log([&] { return std::string("Draw(" + std::to_string(mesh) + ", " + std::to_string(first) + ", " + std::to_string(count) + ")"); });
    if (skip_next_draw_) {
      skip_next_draw_ = false;
      ++stats_.skipped_draws;
      return ReportError("Draw skipped: a command buffer before it failed");
    }
    if (trace_) trace_records_.push_back(Record(mesh));
    ++draws_;
    ++stats_.draws;
  }
  void Flush() override { Log([&] { return std::string("Flush()"); }); }
  Image ReadRenderTarget(ShaderAPITextureHandle_t texture, int face) override {
    Log([&] { return "ReadRenderTarget(" + TextureName(texture) + ", " + std::to_string(face) + ")"; });
    return Image(1, 1);
  }
  void ResetRegisters() override {
    Log([&] { return std::string("ResetRegisters()"); });
    for (RegisterFile* file : {&vs_float_, &ps_float_, &vs_int_, &ps_int_, &vs_bool_, &ps_bool_}) file->values.clear();
    ps_textures_.clear();
    vs_textures_.clear();
  }
  void EnableTrace(bool enable) override {
    Log([&] { return std::string("EnableTrace(" + std::to_string(enable) + ")"); });
    trace_ = enable;
    draws_ = 0;
  }
  std::vector<DrawRecord> TakeTrace() override {
    Log([&] { return std::string("TakeTrace()"); });
    return std::exchange(trace_records_, {});
  }
  void SetErrorHandler(ErrorHandler handler) override {
    Log([&] { return std::string("SetErrorHandler()"); });
    handler_ = std::move(handler);
  }
  int ErrorCount() const override { return errors_; }
  // Draw counts only; the fake has no GL state to filter.
  DeviceStats Stats() const override { return stats_; }

 private:
  struct RegisterFile {
    std::map<int, std::array<float, 4>> values;  // only registers written so far
  };

  void CheckThread() {
    if (std::this_thread::get_id() != owner_) ++wrong_thread_calls_;
  }
  // Formats the line only when calls are recorded (benchmarks turn recording off).
  template <typename MakeLine>
  void Log(MakeLine make_line) {
    CheckThread();
    if (record_calls) log_->push_back(make_line());
  }

  template <typename T>
  void Registers(const char* call, char prefix, RegisterFile& file, int registers, int lanes, int first, const T* data, int count) {
    if (first < 0 || count <= 0 || count > registers - first || data == nullptr) {
      Log([&] { return std::string(std::string(call) + "(" + prefix + std::to_string(first) + ", " + std::to_string(count) + ")"); });
      return ReportError(std::string(call) + ": registers " + std::to_string(first) + "+" + std::to_string(count) + " out of range");
    }
    for (int r = 0; r < count; ++r) {
      std::array<float, 4> value{};
      for (int l = 0; l < lanes; ++l) value[static_cast<std::size_t>(l)] = static_cast<float>(data[r * lanes + l]);
      file.values[first + r] = value;
    }
    Log([&] {
      std::string line = std::string(call) + "(" + prefix + std::to_string(first) + ", " + std::to_string(count) + ":";
      for (int r = 0; r < count * lanes; ++r) {
        line += (r % lanes == 0 ? " (" : " ") + FormatFloat(static_cast<float>(data[r]));
        if ((r + 1) % lanes == 0) line += ")";
      }
      return line + ")";
    });
  }

  std::string TextureName(ShaderAPITextureHandle_t texture) const {
    if (texture == INVALID_SHADERAPI_TEXTURE_HANDLE) return "none";
    auto it = textures_.find(texture);
    return it == textures_.end() ? "#" + std::to_string(texture) + "?" : it->second.name;
  }

  static std::uint64_t HashOf(const ShadowState& s) {
    std::uint64_t hash = 1469598103934665603ull;
    auto mix = [&hash](unsigned value) { hash = (hash ^ value) * 1099511628211ull; };
    mix(s.depth_test), mix(s.depth_write), mix(static_cast<unsigned>(s.depth_func)), mix(static_cast<unsigned>(s.cull));
    mix(s.blend), mix(static_cast<unsigned>(s.src_blend)), mix(static_cast<unsigned>(s.dst_blend));
    mix(static_cast<unsigned>(s.blend_op)), mix(s.color_write), mix(s.alpha_write), mix(s.srgb_write), mix(s.alpha_test);
    mix(static_cast<unsigned>(s.alpha_func)), mix(s.alpha_ref);
    return hash;
  }

  static void Trace(std::vector<TracedConstant>& out, const char* stage, const char* kind, char prefix, const RegisterFile& file) {
    for (const auto& [reg, value] : file.values) {
      out.push_back(TracedConstant{stage, kind, reg, std::string(1, prefix) + std::to_string(reg), value});
    }
  }

  DrawRecord Record(MeshHandle mesh) const {
    DrawRecord record;
    record.draw = draws_;
    record.vertex_shader = vs_ != 0 && vs_ <= shaders_.size() ? shaders_[vs_ - 1].name : "";
    record.pixel_shader = ps_ != 0 && ps_ <= shaders_.size() ? shaders_[ps_ - 1].name : "";
    record.vs_dynamic = vs_dynamic_;
    record.ps_dynamic = ps_dynamic_;
    Trace(record.constants, "vs", "float", 'c', vs_float_);
    Trace(record.constants, "ps", "float", 'c', ps_float_);
    Trace(record.constants, "vs", "int", 'i', vs_int_);
    Trace(record.constants, "ps", "int", 'i', ps_int_);
    Trace(record.constants, "vs", "bool", 'b', vs_bool_);
    Trace(record.constants, "ps", "bool", 'b', ps_bool_);
    for (const auto& [stage, texture] : ps_textures_) AddTexture(record, "ps", stage, texture);
    for (const auto& [stage, texture] : vs_textures_) AddTexture(record, "vs", stage, texture);
    record.shadow_state_hash = HashOf(shadow_);
    if (mesh != 0 && mesh <= meshes_.size()) record.primitive_count = static_cast<std::uint32_t>(meshes_[mesh - 1].indices.size() / 3);
    return record;
  }

  void AddTexture(DrawRecord& record, const char* stage, int sampler, ShaderAPITextureHandle_t texture) const {
    if (texture == INVALID_SHADERAPI_TEXTURE_HANDLE) return;
    auto it = textures_.find(texture);
    const std::string type = it != textures_.end() && it->second.type == TextureType::kCube ? "cube" : "2d";
    record.textures.push_back(TracedTexture{stage, sampler, TextureName(texture), type});
  }

  std::shared_ptr<CallLog> log_;
  std::thread::id owner_ = std::this_thread::get_id();
  int wrong_thread_calls_ = 0;
  RegisterFile vs_float_, ps_float_, vs_int_, ps_int_, vs_bool_, ps_bool_;
  std::map<int, ShaderAPITextureHandle_t> ps_textures_, vs_textures_;
  std::map<ShaderAPITextureHandle_t, TextureDesc> textures_;
  std::vector<ShaderDesc> shaders_;
  std::vector<MeshDesc> meshes_;
  ShaderHandle vs_ = 0, ps_ = 0;
  int vs_dynamic_ = 0, ps_dynamic_ = 0;
  ShadowState shadow_;
  bool skip_next_draw_ = false;
  bool trace_ = false;
  int draws_ = 0;
  DeviceStats stats_;
  std::vector<DrawRecord> trace_records_;
  int errors_ = 0;
  ErrorHandler handler_;
};

}  // namespace p9::testing
