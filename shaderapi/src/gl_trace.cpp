// The per-draw trace of CShaderAPIOSMesa: every register the draw's modules declare, with its
// value at draw time, and every texture bound to a sampler they declare.
#include <cstdio>

#include "osmesa_device.h"
#include "shaderapi/tracejson.h"

namespace p9 {
namespace {

std::string MemberName(const ReflectedMember& m, std::uint32_t element) {
  if (m.array_length == 0 && m.registers == 1) return m.name;
  return m.name + "[" + std::to_string(element) + "]";
}

void TraceFloatBlock(const ReflectedBlock& block, const char* stage, const RegisterFile<float>& file,
                     std::vector<TracedConstant>& out) {
  for (const ReflectedMember& m : block.members) {
    for (std::uint32_t r = 0; r < m.registers; ++r) {
      const auto reg = static_cast<int>(m.FirstRegister() + r);
      if (reg >= file.Size()) break;
      TracedConstant c{stage, "float", reg, MemberName(m, r / m.element_registers), {}};
      if (m.element_registers > 1) c.name += "." + std::to_string(r % m.element_registers);
      std::copy_n(file.Register(reg), 4, c.value.begin());
      out.push_back(std::move(c));
    }
  }
}

void TraceIntBoolBlock(const ReflectedBlock& block, const char* stage, const RegisterFile<int>& file,
                       std::vector<TracedConstant>& out) {
  for (const ReflectedMember& m : block.members) {
    for (std::uint32_t r = 0; r < m.registers; ++r) {
      const auto slot = static_cast<int>(m.FirstRegister() + r);
      if (slot >= kIntConstants + kBoolConstants) break;  // the alpha-test slot is not a DX9 register
      const bool is_bool = slot >= kIntConstants;
      TracedConstant c{stage, is_bool ? "bool" : "int", is_bool ? slot - kIntConstants : slot, MemberName(m, r), {}};
      for (int k = 0; k < 4; ++k) c.value[static_cast<std::size_t>(k)] = static_cast<float>(file.Register(slot)[k]);
      out.push_back(std::move(c));
    }
  }
}

}  // namespace

void CShaderAPIOSMesa::RecordDraw(const GlShader& vs, const GlShader& ps, std::uint32_t primitives) {
  DrawRecord record;
  record.draw = static_cast<int>(trace_.size());
  record.vertex_shader = vs.desc.name;
  record.pixel_shader = ps.desc.name;
  record.vs_static = vs.desc.static_index;
  record.ps_static = ps.desc.static_index;
  record.vs_dynamic = vs_index_;
  record.ps_dynamic = ps_index_;
  for (const SpecConstant& c : ps.desc.spec_constants) record.ps_spec_constants.push_back({c.id, c.value});
  record.shadow_state_hash = Hash(shadow_);
  record.primitive_count = primitives;
  const ShaderReflection& vr = vs.modules[static_cast<std::size_t>(vs_index_)].reflection;
  const ShaderReflection& pr = ps.modules[static_cast<std::size_t>(ps_index_)].reflection;
  if (const auto* b = vr.BlockAtBinding(kVertexFloatBlockBinding)) TraceFloatBlock(*b, "vs", vs_float_, record.constants);
  if (const auto* b = vr.BlockAtBinding(kVertexIntBoolBlockBinding)) TraceIntBoolBlock(*b, "vs", vs_intbool_, record.constants);
  if (const auto* b = pr.BlockAtBinding(kPixelFloatBlockBinding)) TraceFloatBlock(*b, "ps", ps_float_, record.constants);
  if (const auto* b = pr.BlockAtBinding(kPixelIntBoolBlockBinding)) TraceIntBoolBlock(*b, "ps", ps_intbool_, record.constants);
  auto trace_samplers = [&](const ShaderReflection& reflection, const char* stage, std::uint32_t base) {
    for (const ReflectedSampler& s : reflection.samplers) {
      const std::uint32_t unit = s.binding;
      auto it = unit < bound_textures_.size() ? textures_.find(bound_textures_[unit]) : textures_.end();
      const std::string name = it == textures_.end() ? "(none)" : it->second.desc.name;
      const bool cube = it != textures_.end() && it->second.desc.type == TextureType::kCube;
      record.textures.push_back({stage, static_cast<int>(unit - base), name, cube ? "cube" : "2d"});
    }
  };
  trace_samplers(vr, "vs", kVertexSamplerUnitBase);
  trace_samplers(pr, "ps", 0);
  trace_.push_back(std::move(record));
}

void CShaderAPIOSMesa::EnableTrace(bool enable) { tracing_ = enable; }

std::vector<DrawRecord> CShaderAPIOSMesa::TakeTrace() {
  std::vector<DrawRecord> out;
  out.swap(trace_);
  return out;
}

nlohmann::ordered_json DrawRecordJson(const DrawRecord& d) {
  nlohmann::ordered_json constants = nlohmann::ordered_json::array();
  for (const auto& c : d.constants)
    constants.push_back({{"stage", c.stage}, {"kind", c.kind}, {"register", c.reg}, {"name", c.name}, {"value", c.value}});
  nlohmann::ordered_json textures = nlohmann::ordered_json::array();
  for (const auto& t : d.textures) textures.push_back({{"stage", t.stage}, {"sampler", t.sampler}, {"name", t.name}, {"type", t.type}});
  nlohmann::ordered_json spec = nlohmann::ordered_json::array();
  for (const auto& c : d.ps_spec_constants) spec.push_back({{"id", c.id}, {"value", c.value}});
  char hash[17];
  std::snprintf(hash, sizeof(hash), "%016llx", static_cast<unsigned long long>(d.shadow_state_hash));
  return {{"draw", d.draw},
          {"vertex_shader", {{"name", d.vertex_shader}, {"static", d.vs_static}, {"dynamic", d.vs_dynamic}}},
          {"pixel_shader", {{"name", d.pixel_shader}, {"static", d.ps_static}, {"dynamic", d.ps_dynamic}, {"spec_constants", spec}}},
          {"shadow_state_hash", hash},
          {"primitives", d.primitive_count},
          {"constants", constants},
          {"textures", textures}};
}

nlohmann::ordered_json TraceJson(const std::vector<DrawRecord>& trace) {
  nlohmann::ordered_json draws = nlohmann::ordered_json::array();
  for (const DrawRecord& d : trace) draws.push_back(DrawRecordJson(d));
  return {{"version", kTraceSchemaVersion}, {"draws", draws}};
}

std::string TraceToJson(const std::vector<DrawRecord>& trace) { return TraceJson(trace).dump(2) + "\n"; }

}  // namespace p9
