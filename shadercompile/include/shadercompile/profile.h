// DX9 shader profiles and their limits (docs/shader-model-limits.md cites the Microsoft pages).
#pragma once

#include <optional>
#include <string_view>

#include "shaderapi/types.h"

namespace p9 {

enum class Profile : std::uint8_t { kVs20, kVs30, kPs20, kPs2b, kPs30 };

// Limits of one profile. A slot or executed limit of 0 means "not a separate limit here".
struct ProfileLimits {
  std::string_view name;
  ShaderStage stage;
  int arithmetic_slots;     // separate arithmetic instruction slots (ps_2_x, fxc X5608)
  int texture_slots;        // separate texture instruction slots (ps_2_x, fxc X5609)
  int total_slots;          // shared instruction slots, arithmetic + texture (vs, ps_3_0)
  int executed_limit;       // executed instructions; 0 = every loop unrolls, executed == static
  int float_constants;      // c#
  int int_constants;        // i#
  int bool_constants;       // b#
  int samplers;             // s# (vs_3_0: D3DVERTEXTEXTURESAMPLER0..3)
  int inputs;               // v# (vs) or t# + v# (ps_2_x) / v# (ps_3_0)
  int outputs;              // o# (vs, without oPos) or oC# (ps)
  int max_loop_iterations;  // loop/rep count limit
  int max_loop_nesting;     // nested loop/rep depth
  bool loops_stay_loops;    // false: fxc unrolls every loop (ps_2_0, ps_2_b)
  bool dynamic_flow_control;  // data-dependent branches, break, early return
};

const ProfileLimits& GetProfileLimits(Profile profile);
[[nodiscard]] std::optional<Profile> ParseProfile(std::string_view name);  // "ps_2_b", also "ps20b"
std::string_view ProfileName(Profile profile);

}  // namespace p9
