#include "shadercompile/shaderloader.h"

#include <stdexcept>
#include <vector>

#include "shadercompile/glsl.h"

namespace p9 {
namespace {

// Dynamic combo indices (skipped or not) that belong to `static_index`.
std::vector<std::int64_t> DynamicIndices(const ComboHeader& header, std::int64_t static_index) {
  ComboHeader unskipped = header;
  unskipped.skips.clear();  // enumerate every combo; the caller sees skipped ones as empty
  std::vector<std::int64_t> out;
  for (const Combo& combo : EnumerateCombos(unskipped))
    if (combo.static_index == static_index) out.push_back(combo.dynamic_index);
  return out;
}

template <typename Lookup>
ShaderDesc BuildDesc(const std::string& name, ShaderStage stage, const ComboHeader& header, std::int64_t static_index,
                     Lookup&& lookup) {
  ShaderDesc desc;
  desc.name = name;
  desc.stage = stage;
  desc.static_index = static_cast<int>(static_index);
  for (const std::int64_t dynamic : DynamicIndices(header, static_index)) {
    const auto slot = static_cast<std::size_t>(dynamic);
    if (desc.dynamic_combos.size() <= slot) desc.dynamic_combos.resize(slot + 1);
    const auto words = lookup(dynamic);
    desc.dynamic_combos[slot].assign(words.begin(), words.end());
  }
  return desc;
}

}  // namespace

ShaderDesc ShaderDescFromArchive(const ComboArchive& archive, std::int64_t static_index) {
  return BuildDesc(archive.shader_name(), archive.stage(), archive.header(), static_index,
                   [&](std::int64_t dynamic) { return archive.Find(static_index, dynamic); });
}

ShaderDesc ShaderDescFromCache(ComboCache& cache, const std::string& name, ShaderStage stage, std::int64_t static_index,
                               std::vector<ShaderDiagnostic>* diagnostics) {
  return BuildDesc(name, stage, cache.header(), static_index,
                   [&](std::int64_t dynamic) { return cache.Get(static_index, dynamic, diagnostics); });
}

ShaderHandle CreateShaderFromGlsl(IShaderAPI& api, const std::string& name, ShaderStage stage, const std::string& glsl) {
  GlslCompileOptions options;
  options.file_name = name + (stage == ShaderStage::kVertex ? ".vert" : ".frag");
  GlslCompileResult result = CompileGlslToSpirv(glsl, stage, options);
  if (!result.ok) throw std::runtime_error("shader " + options.file_name + " does not compile:\n" + result.diagnostics);
  ShaderDesc desc;
  desc.name = name;
  desc.stage = stage;
  desc.dynamic_combos.push_back(std::move(result.spirv));
  return api.CreateShader(desc);
}

}  // namespace p9
