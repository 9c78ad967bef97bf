// The built-in per-instance command set (Source: CommandBufferInstanceCommand_t), defined once.
//
// Same macro shape as commandbuffer_ops.inc (P9_CBICMD instead of P9_CBCMD). Opcodes after the
// last one here are handed out at run time to commands registered in instancecommands.h.
// END, JUMP and JSR must stay first, in this order (shared with CBCMD_END/JUMP/JSR).
P9_CBICMD(CBICMD_END)
P9_CBICMD(CBICMD_JUMP, P9_OPERAND(kTarget, "target"))
P9_CBICMD(CBICMD_JSR, P9_OPERAND(kTarget, "target"))
// Lights `first` and `first` + 1 of the instance, four registers each from c[reg], as
// stdshaders' common/lighting.inc reads them: (position, 1 / (inner_cos - outer_cos)), (colour,
// spot exponent), (direction, outer_cos), (attenuation, 1 for a spot); non-spots get outer_cos -2,
// the sun a position 10^8 units back along its direction and attenuation (1, 0, 0). A light the
// instance does not have (or past kMaxInstanceLights) is black.
P9_CBICMD(CBICMD_SETPIXELSHADERLOCALLIGHTING, P9_REGISTERS(kPixelRegister, "register", kLightRegisters * kLightsPerCommand), P9_OPERAND(kInt32, "first"))
// c[reg + i] = (ambient_cube[i], 0) for +X, -X, +Y, -Y, +Z, -Z.
P9_CBICMD(CBICMD_SETPIXELSHADERAMBIENTLIGHTCUBE, P9_REGISTERS(kPixelRegister, "register", 6))
// c[reg + i] = row i of the model-to-world matrix3x4_t.
P9_CBICMD(CBICMD_SETVERTEXSHADERMODELTOWORLD, P9_REGISTERS(kVertexRegister, "register", 3))
// s[sampler] = instance.env_cubemap.
P9_CBICMD(CBICMD_BIND_ENV_CUBEMAP_TEXTURE, P9_OPERAND(kSampler, "sampler"))
