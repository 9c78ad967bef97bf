#include "shaderapi/queuedshaderapi.h"

#include <array>
#include <condition_variable>
#include <deque>
#include <exception>
#include <future>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "shaderapi/commandbuffer.h"

namespace p9 {
namespace {

using Call = std::function<void(IShaderAPI&)>;

// The render thread and its FIFO of recorded calls. Separate from the IShaderAPI facade so that
// const methods (ErrorCount) can enqueue too.
class RenderQueue {
 public:
  explicit RenderQueue(std::function<std::unique_ptr<IShaderAPI>()> make_device) {
    std::promise<void> ready;
    std::future<void> created = ready.get_future();
    thread_ = std::thread([this, make = std::move(make_device), ready = std::move(ready)]() mutable { Main(make, ready); });
    try {
      created.get();
    } catch (...) {
      thread_.join();
      throw;
    }
  }

  ~RenderQueue() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    work_.notify_one();
    thread_.join();
  }

  void Enqueue(Call call) {
    {
      std::lock_guard lock(mutex_);
      calls_.push_back(std::move(call));
    }
    work_.notify_one();
  }

  // Enqueues `f` and waits for its result (rethrowing what it threw).
  template <typename F>
  auto Wait(F f) -> decltype(f(std::declval<IShaderAPI&>())) {
    using Result = decltype(f(std::declval<IShaderAPI&>()));
    auto promise = std::make_shared<std::promise<Result>>();
    std::future<Result> result = promise->get_future();
    Enqueue([promise, f = std::move(f)](IShaderAPI& device) {
      try {
        promise->set_value(f(device));
      } catch (...) {
        promise->set_exception(std::current_exception());
      }
    });
    return result.get();
  }

  void WaitIdle() {
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [this] { return calls_.empty() && !busy_; });
  }

 private:
  void Main(std::function<std::unique_ptr<IShaderAPI>()>& make, std::promise<void>& ready) {
    try {
      device_ = make();
      if (device_ == nullptr) throw std::runtime_error("CreateQueuedShaderAPI: make_device returned null");
    } catch (...) {
      ready.set_exception(std::current_exception());
      return;
    }
    ready.set_value();
    Loop();
    device_.reset();  // destroyed on the thread that created it
  }

  void Loop() {
    std::unique_lock lock(mutex_);
    for (;;) {
      work_.wait(lock, [this] { return stop_ || !calls_.empty(); });
      if (calls_.empty()) return;  // stopping, and drained
      Call call = std::move(calls_.front());
      calls_.pop_front();
      busy_ = true;
      lock.unlock();
      Play(call);
      call = nullptr;  // release captured copies outside the lock
      lock.lock();
      busy_ = false;
      if (calls_.empty()) idle_.notify_all();
    }
  }

  // A device that throws from a call with no result to carry it is reported, not fatal.
  void Play(const Call& call) {
    try {
      call(*device_);
    } catch (const std::exception& e) {
      device_->ReportError(std::string("queued call threw: ") + e.what());
    } catch (...) {
      device_->ReportError("queued call threw");
    }
  }

  std::mutex mutex_;
  std::condition_variable work_, idle_;
  std::deque<Call> calls_;
  bool busy_ = false;
  bool stop_ = false;
  std::unique_ptr<IShaderAPI> device_;  // used on the render thread only
  std::thread thread_;
};

// Copies `count` registers of `lanes` values, or nothing when count is outside the register file
// (the device then reports the call, exactly as it would the original, without us reading past
// what the caller may own).
template <typename T>
std::optional<std::vector<T>> CopyRegisters(const T* data, int count, int lanes, int registers) {
  if (data == nullptr || count <= 0 || count > registers) return std::nullopt;
  return std::vector<T>(data, data + static_cast<std::size_t>(count) * static_cast<std::size_t>(lanes));
}

template <typename T>
const T* DataOf(const std::optional<std::vector<T>>& values) {
  return values ? values->data() : nullptr;
}

class QueuedShaderAPI final : public IShaderAPI {
 public:
  explicit QueuedShaderAPI(std::function<std::unique_ptr<IShaderAPI>()> make_device)
      : queue_(std::make_unique<RenderQueue>(std::move(make_device))) {}

  void SetVertexShaderConstant(int first, const float* data, int count) override {
    Enqueue([first, count, v = CopyRegisters(data, count, 4, kVertexFloatConstants)](IShaderAPI& d) {
      d.SetVertexShaderConstant(first, DataOf(v), count);
    });
  }
  void SetPixelShaderConstant(int first, const float* data, int count) override {
    Enqueue([first, count, v = CopyRegisters(data, count, 4, kPixelFloatConstants)](IShaderAPI& d) {
      d.SetPixelShaderConstant(first, DataOf(v), count);
    });
  }
  void SetIntegerVertexShaderConstant(int first, const int* data, int count) override {
    Enqueue([first, count, v = CopyRegisters(data, count, 4, kIntConstants)](IShaderAPI& d) {
      d.SetIntegerVertexShaderConstant(first, DataOf(v), count);
    });
  }
  void SetIntegerPixelShaderConstant(int first, const int* data, int count) override {
    Enqueue([first, count, v = CopyRegisters(data, count, 4, kIntConstants)](IShaderAPI& d) {
      d.SetIntegerPixelShaderConstant(first, DataOf(v), count);
    });
  }
  void SetBooleanVertexShaderConstant(int first, const int* data, int count) override {
    Enqueue([first, count, v = CopyRegisters(data, count, 1, kBoolConstants)](IShaderAPI& d) {
      d.SetBooleanVertexShaderConstant(first, DataOf(v), count);
    });
  }
  void SetBooleanPixelShaderConstant(int first, const int* data, int count) override {
    Enqueue([first, count, v = CopyRegisters(data, count, 1, kBoolConstants)](IShaderAPI& d) {
      d.SetBooleanPixelShaderConstant(first, DataOf(v), count);
    });
  }
  void BindTexture(Sampler_t stage, ShaderAPITextureHandle_t texture) override {
    Enqueue([=](IShaderAPI& d) { d.BindTexture(stage, texture); });
  }
  void BindVertexTexture(VertexTextureSampler_t stage, ShaderAPITextureHandle_t texture) override {
    Enqueue([=](IShaderAPI& d) { d.BindVertexTexture(stage, texture); });
  }
  void SetVertexShaderIndex(int index) override { Enqueue([=](IShaderAPI& d) { d.SetVertexShaderIndex(index); }); }
  void SetPixelShaderIndex(int index) override { Enqueue([=](IShaderAPI& d) { d.SetPixelShaderIndex(index); }); }
  [[nodiscard]] bool ExecuteCommandBuffer(const CommandBuffer& buffer) override {
    // The device reports a malformed buffer through the error handler (on the render thread) and
    // skips the next draw itself; the caller was already told "recorded", so nothing reads it here.
    Enqueue([buffer](IShaderAPI& d) { static_cast<void>(d.ExecuteCommandBuffer(buffer)); });
    return true;
  }
  [[nodiscard]] bool ExecuteInstanceCommandBuffer(const CommandBuffer& buffer, const InstanceContext& instance) override {
    // As ExecuteCommandBuffer: failures are reported and handled by the device on playback.
    Enqueue([buffer, instance](IShaderAPI& d) { static_cast<void>(d.ExecuteInstanceCommandBuffer(buffer, instance)); });
    return true;
  }
  void ReportError(std::string_view message) override {
    Enqueue([m = std::string(message)](IShaderAPI& d) { d.ReportError(m); });
  }

  [[nodiscard]] ShaderAPITextureHandle_t CreateTexture(const TextureDesc& desc) override {
    return queue_->Wait([desc](IShaderAPI& d) { return d.CreateTexture(desc); });
  }
  void UploadTexture(ShaderAPITextureHandle_t texture, int face, int mip, const Image& image) override {
    Enqueue([=](IShaderAPI& d) { d.UploadTexture(texture, face, mip, image); });
  }
  void UploadCompressedTexture(ShaderAPITextureHandle_t texture, int face, int mip, std::uint32_t format,
                               std::span<const std::byte> blocks, int width, int height) override {
    Enqueue([=, copy = std::vector<std::byte>(blocks.begin(), blocks.end())](IShaderAPI& d) {
      d.UploadCompressedTexture(texture, face, mip, format, copy, width, height);
    });
  }
  void DeleteTexture(ShaderAPITextureHandle_t texture) override { Enqueue([=](IShaderAPI& d) { d.DeleteTexture(texture); }); }
  [[nodiscard]] ShaderHandle CreateShader(const ShaderDesc& desc) override {
    return queue_->Wait([desc](IShaderAPI& d) { return d.CreateShader(desc); });
  }
  [[nodiscard]] MeshHandle CreateMesh(const MeshDesc& desc) override {
    return queue_->Wait([desc](IShaderAPI& d) { return d.CreateMesh(desc); });
  }

  void SetShadowState(const ShadowState& state) override { Enqueue([=](IShaderAPI& d) { d.SetShadowState(state); }); }
  void SetSamplerState(Sampler_t stage, const SamplerState& state) override {
    Enqueue([=](IShaderAPI& d) { d.SetSamplerState(stage, state); });
  }
  void SetVertexShader(ShaderHandle shader) override { Enqueue([=](IShaderAPI& d) { d.SetVertexShader(shader); }); }
  void SetPixelShader(ShaderHandle shader) override { Enqueue([=](IShaderAPI& d) { d.SetPixelShader(shader); }); }
  void SetRenderTarget(ShaderAPITextureHandle_t color, int face, ShaderAPITextureHandle_t depth) override {
    Enqueue([=](IShaderAPI& d) { d.SetRenderTarget(color, face, depth); });
  }
  void SetViewport(int x, int y, int width, int height) override {
    Enqueue([=](IShaderAPI& d) { d.SetViewport(x, y, width, height); });
  }
  void ClearBuffers(bool color, bool depth, const float rgba[4], float z) override {
    std::optional<std::array<float, 4>> c;
    if (rgba != nullptr) c = std::array<float, 4>{rgba[0], rgba[1], rgba[2], rgba[3]};
    Enqueue([=](IShaderAPI& d) { d.ClearBuffers(color, depth, c ? c->data() : nullptr, z); });
  }
  void Draw(MeshHandle mesh, int first, int count) override { Enqueue([=](IShaderAPI& d) { d.Draw(mesh, first, count); }); }

  void Flush() override {
    Enqueue([](IShaderAPI& d) { d.Flush(); });
    queue_->WaitIdle();
  }
  [[nodiscard]] Image ReadRenderTarget(ShaderAPITextureHandle_t texture, int face) override {
    return queue_->Wait([=](IShaderAPI& d) { return d.ReadRenderTarget(texture, face); });
  }
  void ResetRegisters() override { Enqueue([](IShaderAPI& d) { d.ResetRegisters(); }); }
  void EnableTrace(bool enable) override { Enqueue([=](IShaderAPI& d) { d.EnableTrace(enable); }); }
  std::vector<DrawRecord> TakeTrace() override {
    return queue_->Wait([](IShaderAPI& d) { return d.TakeTrace(); });
  }
  void SetErrorHandler(ErrorHandler handler) override {
    Enqueue([h = std::move(handler)](IShaderAPI& d) { d.SetErrorHandler(h); });
  }
  DeviceStats Stats() const override {
    return queue_->Wait([](IShaderAPI& d) { return d.Stats(); });
  }
  int ErrorCount() const override {
    return queue_->Wait([](IShaderAPI& d) { return d.ErrorCount(); });
  }

 private:
  void Enqueue(Call call) { queue_->Enqueue(std::move(call)); }

  std::unique_ptr<RenderQueue> queue_;
};

}  // namespace

std::unique_ptr<IShaderAPI> CreateQueuedShaderAPI(std::function<std::unique_ptr<IShaderAPI>()> make_device) {
  return std::make_unique<QueuedShaderAPI>(std::move(make_device));
}

}  // namespace p9
