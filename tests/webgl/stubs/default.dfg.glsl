// Hand-written stand-in for the generated lookup of configs/default.toml's dfg table, written to the
// shared contract (T NAME_lookup(sampler2D tex, float NoV, float roughness)) so that the harness
// runs before the generator exists; used only for a table that has no generated NAME.glsl.
// 128 x 128 texel centres, x = NoV, y = perceptual roughness r: the texture coordinate is (NoV, r).
vec2 dfg_lookup(sampler2D tex, float NoV, float roughness) {
  return texture(tex, clamp(vec2(NoV, roughness), 0.0, 1.0)).rg;
}
