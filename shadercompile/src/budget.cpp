#include "budget.h"

#include <glslang/MachineIndependent/localintermediate.h>

#include <algorithm>
#include <cctype>

namespace p9 {
namespace {

// Unsized arrays (the built-in gl_ClipDistance[] of vertex shaders, say) count as one element:
// glslang's getCumulativeSize() is only defined for sized arrays.
int ArrayCount(const glslang::TType& type) {
  if (!type.isSizedArray()) return 1;
  return std::max(1, type.getArraySizes()->getCumulativeSize());
}

// DX9 registers are float4: every array element and matrix column takes a register of its own.
int RegistersOf(const glslang::TType& type) {
  if (type.isStruct()) {
    int sum = 0;
    for (const glslang::TTypeLoc& member : *type.getStruct()) sum += RegistersOf(*member.type);
    return sum * ArrayCount(type);
  }
  const int per_element = type.isMatrix() ? type.getMatrixCols() : 1;
  return per_element * ArrayCount(type);
}

bool IsIntOrBool(const glslang::TType& type) {
  const auto basic = type.getBasicType();
  return basic == glslang::EbtInt || basic == glslang::EbtUint || basic == glslang::EbtBool;
}

// Highest register + 1 a std140 block touches: member register = offset / 16.
int BlockRegisters(const glslang::TType& block) {
  int running = 0, end = 0;
  for (const glslang::TTypeLoc& member : *block.getStruct()) {
    int size = 0;
    glslang::TIntermediate::updateOffset(block, *member.type, running, size);
    if (member.type->getQualifier().hasOffset()) running = member.type->getQualifier().layoutOffset;
    end = std::max(end, (running + size + 15) / 16);
    running += size;
  }
  return end;
}

struct Location {
  int line = 1;
  int column = 1;
};

// First whole-word occurrence of `name` in the source.
Location FindDeclaration(const std::string& source, const std::string& name) {
  Location loc;
  std::size_t pos = 0;
  while ((pos = source.find(name, pos)) != std::string::npos) {
    const bool word_start = pos == 0 || !(std::isalnum(static_cast<unsigned char>(source[pos - 1])) || source[pos - 1] == '_');
    const std::size_t after = pos + name.size();
    const bool word_end = after >= source.size() || !(std::isalnum(static_cast<unsigned char>(source[after])) || source[after] == '_');
    if (word_start && word_end) break;
    pos = after;
  }
  if (pos == std::string::npos) return loc;
  for (std::size_t i = 0; i < pos; ++i) {
    if (source[i] == '\n') loc.line++, loc.column = 1;
    else loc.column++;
  }
  return loc;
}

struct Counter {
  int used = 0;
  std::string first_over;  // the variable that crossed the limit
};

void Add(Counter& counter, int registers, int limit, const std::string& name) {
  counter.used += registers;
  if (counter.used > limit && counter.first_over.empty()) counter.first_over = name;
}

std::string NameOf(const glslang::TIntermSymbol& symbol) {
  const glslang::TType& type = symbol.getType();
  if (type.getBasicType() == glslang::EbtBlock && symbol.getName().compare(0, 5, "anon@") == 0) return type.getTypeName().c_str();
  return symbol.getName().c_str();
}

}  // namespace

ResourceUsage CheckBudgets(TIntermNode* root, const ProfileLimits& limits, const std::string& source,
                           const std::string& file, std::vector<ShaderDiagnostic>* diagnostics) {
  ResourceUsage usage;
  glslang::TIntermAggregate* top = root ? root->getAsAggregate() : nullptr;
  if (top == nullptr || top->getSequence().empty()) return usage;
  glslang::TIntermAggregate* objects = top->getSequence().back()->getAsAggregate();
  if (objects == nullptr || objects->getOp() != glslang::EOpLinkerObjects) return usage;

  Counter floats, ints, samplers, inputs, outputs;
  // Loose int/bool uniforms live in float registers where the profile has no i#/b# (ps_2_x).
  const bool int_registers = limits.int_constants > 0;
  for (TIntermNode* node : objects->getSequence()) {
    const glslang::TIntermSymbol* symbol = node->getAsSymbolNode();
    if (symbol == nullptr) continue;
    const glslang::TType& type = symbol->getType();
    const glslang::TQualifier& q = type.getQualifier();
    const std::string name = NameOf(*symbol);
    if (q.builtIn != glslang::EbvNone) continue;
    if (q.storage == glslang::EvqUniform && type.getBasicType() == glslang::EbtSampler && !type.isImage()) {
      Add(samplers, ArrayCount(type), limits.samplers, name);
    } else if (q.storage == glslang::EvqUniform && type.getBasicType() == glslang::EbtBlock) {
      Add(floats, BlockRegisters(type), limits.float_constants, name);
    } else if (q.storage == glslang::EvqUniform && !type.isImage()) {
      if (IsIntOrBool(type) && int_registers) Add(ints, RegistersOf(type), limits.int_constants + limits.bool_constants, name);
      else Add(floats, RegistersOf(type), limits.float_constants, name);
    } else if (q.storage == glslang::EvqVaryingIn) {
      Add(inputs, RegistersOf(type), limits.inputs, name);
    } else if (q.storage == glslang::EvqVaryingOut) {
      Add(outputs, RegistersOf(type), limits.outputs, name);
    }
  }
  usage = {floats.used, ints.used, samplers.used, inputs.used, outputs.used};
  if (diagnostics == nullptr) return usage;
  auto report = [&](const Counter& counter, int limit, Rule rule, const char* what) {
    if (counter.used <= limit) return;
    const Location loc = FindDeclaration(source, counter.first_over);
    diagnostics->push_back({file, loc.line, loc.column, ShaderSeverity::kError, rule,
                            std::string("'") + counter.first_over + "' brings the shader to " + std::to_string(counter.used) +
                                " " + what + "; " + std::string(limits.name) + " has " + std::to_string(limit)});
  };
  report(floats, limits.float_constants, Rule::kFloatConstants, "float constant registers");
  report(ints, limits.int_constants + limits.bool_constants, Rule::kIntBoolConstants, "integer/boolean constant registers");
  report(samplers, limits.samplers, Rule::kSamplers, "samplers");
  report(inputs, limits.inputs, Rule::kInputs, "input registers");
  report(outputs, limits.outputs, Rule::kOutputs, "output registers");
  return usage;
}

}  // namespace p9
