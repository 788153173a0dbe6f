// SPDX-License-Identifier: MIT
// The apply functions of the generated shader code: each quantity a table's channels hold (the
// split-sum scale A and bias B, the albedo E, E_avg, Lambda, G1, the sheen albedo, Fd, F_avg, the
// glass albedos) used as its source uses it. A function is written when the table holds every
// quantity it needs, whatever kind or combination of kinds holds them.
#include <optional>
#include <string>

#include "io/shader_dialect.h"

namespace brdfbake {

namespace {

/// Where the table holds each quantity: the channel index, or -1.
struct Quantities {
  int A = -1, B = -1, E = -1, E_avg = -1, Lambda = -1, G1 = -1, sheen = -1, Fd = -1, F_avg = -1;
  int glass_E_R = -1, glass_E_T = -1, glass_E = -1;
  bool glass_averages = false;  ///< E_avg is glass_eavg's (a dielectric's), not eavg's
};

/// "kind:channel" of channel c: the table's kind, or for a combined table the source that
/// combine.cpp names in attribute source.NAME ("channel B of kind dfg ...").
std::string source_of(const Table& t, int c) {
  const std::string& as = t.channels[c].name;
  if (t.kind != "combined") return t.kind + ":" + as;
  const std::string s = t.attribute("source." + as);
  const std::string of = " of kind ";
  const size_t at = s.find(of);
  if (s.rfind("channel ", 0) != 0 || at == std::string::npos) return "";
  const size_t end = s.find_first_of(" ,(", at + of.size());
  return s.substr(at + of.size(), end - at - of.size()) + ":" + s.substr(8, at - 8);
}

Quantities quantities_of(const Table& t) {
  Quantities q;
  const auto take = [](int& slot, int c) { slot = slot < 0 ? c : slot; };  // the first of copies
  for (int c = 0; c < t.channel_count(); ++c) {
    const std::string s = source_of(t, c);
    if (s == "dfg:A") take(q.A, c);
    if (s == "dfg:B") take(q.B, c);
    if (s == "dfg:E" || s == "energy:E") take(q.E, c);
    if (s == "eavg:E_avg") take(q.E_avg, c);
    if (s == "glass_eavg:E_avg") take(q.E_avg, c), q.glass_averages = true;
    if (s == "g1:Lambda") take(q.Lambda, c);
    if (s == "g1:G1") take(q.G1, c);
    if (s == "sheen:E") take(q.sheen, c);
    if (s == "diffuse:Fd") take(q.Fd, c);
    if (s == "favg:F_avg") take(q.F_avg, c);
    if (s == "glass:E_R") take(q.glass_E_R, c);
    if (s == "glass:E_T") take(q.glass_E_T, c);
    if (s == "glass:E") take(q.glass_E, c);
  }
  return q;
}

/// Writes the functions of one table: the texel type, the channel expressions, the parameters.
struct Writer {
  const Table& t;
  const Dialect& d;
  std::string id;
  std::vector<ShaderFunction> out;

  int n() const { return t.channel_count(); }
  /// Channel c of the texel variable v (a one-channel texel is the value itself).
  std::string ch(const std::string& v, int c) const { return n() == 1 ? v : v + "." + std::string(1, "xyzw"[c]); }
  ShaderParameter texel(const std::string& name) const { return {d.vec(n()), name, n()}; }
  ShaderParameter vec3(const std::string& name) const { return {d.vec(3), name, 3}; }
  static ShaderParameter scalar(const std::string& name) { return {"float", name, 1}; }

  void add(std::string comment, int result, const std::string& name, std::vector<ShaderParameter> params, std::string body) {
    out.push_back({std::move(comment), d.vec(result), id + "_" + name, std::move(params), result, std::move(body)});
  }
};

/// "(a op b)". (Built from a std::string: "(" + a temporary trips GCC 12's -Wrestrict, PR 105329.)
std::string parenthesised(const std::string& a, const char* op, const std::string& b) {
  std::string s = "(";
  return s.append(a).append(op).append(b).append(")");
}

/// The scale A of v, or E - B when the table holds (B, E) (Filament's layout); nullopt if neither.
std::optional<std::string> scale_of(const Writer& w, const Quantities& q, const std::string& v) {
  if (q.A >= 0) return w.ch(v, q.A);
  if (q.B >= 0 && q.E >= 0) return parenthesised(w.ch(v, q.E), " - ", w.ch(v, q.B));
  return std::nullopt;
}

/// The albedo E of v, or A + B when the table holds (A, B) (E = A + B: the weights sum to 1).
std::optional<std::string> albedo_of(const Writer& w, const Quantities& q, const std::string& v) {
  if (q.E >= 0) return w.ch(v, q.E);
  if (q.A >= 0 && q.B >= 0) return parenthesised(w.ch(v, q.A), " + ", w.ch(v, q.B));
  return std::nullopt;
}

void split_sum(Writer& w, const Quantities& q) {
  const std::string v3 = w.d.vec(3);
  if (q.A >= 0 && q.B >= 0) {
    w.add("// The split-sum specular albedo f0 * A + f90 * B (Karis 2013, \"Real Shading in Unreal Engine 4\", eq. 8):\n"
          "// multiply the prefiltered radiance by it. f90 = 1 (glTF, Frostbite), or UE4's saturate(50 * f0.g).\n",
          3, "specular_albedo", {w.texel("texel"), w.vec3("f0"), w.vec3("f90")},
          "  return f0 * " + w.ch("texel", q.A) + " + f90 * " + w.ch("texel", q.B) + ";\n");
  } else if (q.B >= 0 && q.E >= 0) {
    w.add("// The specular albedo with Filament's multiscatter layout (B, E): mix(dfg.x, dfg.y, f0), as Filament's\n"
          "// specularDFG (shading code, light_indirect.fs) = f0 * A + B with A = E - B: multiply the prefiltered radiance.\n",
          3, "specular_albedo", {w.texel("texel"), w.vec3("f0")},
          "  return " + w.d.lerp() + "(" + w.d.splat(3, w.ch("texel", q.B)) + ", " + w.d.splat(3, w.ch("texel", q.E)) + ", f0);\n");
  }
  const std::optional<std::string> A = scale_of(w, q, "texel");
  if (!A || q.B < 0) return;
  w.add("// The IBL specular albedo with multiple scattering (Fdez-Aguera 2019, \"A Multiple-Scattering Microfacet\n"
        "// Model for Real-Time Image-based Lighting\", JCGT 8(1)): FssEss = f0 A + B, Ess = A + B, Ems = 1 - Ess,\n"
        "// F_avg = f0 + (1 - f0) / 21 (Schlick's), Fms = FssEss F_avg / (1 - Ems F_avg); returns FssEss + Fms Ems.\n",
        3, "multiscatter_specular", {w.texel("texel"), w.vec3("f0")},
        "  float A = " + *A + ";\n  float B = " + w.ch("texel", q.B) + ";\n  " + v3 + " FssEss = f0 * A + B;\n" +
            "  float Ems = 1.0 - (A + B);\n  " + v3 + " Favg = f0 + (1.0 - f0) / 21.0;\n  " + v3 +
            " Fms = FssEss * Favg / (1.0 - Ems * Favg);\n  return FssEss + Fms * Ems;\n");
}

void energy_compensation(Writer& w, const Quantities& q) {
  const std::optional<std::string> E = albedo_of(w, q, "texel");
  if (!E) return;
  w.add("// The energy compensation 1 + f0 (1 / E - 1) (Turquin 2019, \"Practical multiple scattering compensation\n"
        "// for microfacet models\"; Filament's shading code: energyCompensation = 1 + f0 * (1 / dfg.y - 1)): multiply\n"
        "// the single-scattering specular lobe by it.\n",
        3, "energy_compensation", {w.texel("texel"), w.vec3("f0")}, "  return 1.0 + f0 * (1.0 / " + *E + " - 1.0);\n");
}

/// Kulla & Conty's multiple-scattering lobe from E(mu_o), E(mu_i) and E_avg, the table holding
/// either the two E (`E_o`, `E_i` texel parameters) or E_avg.
void kulla_conty_lobe(Writer& w, std::vector<ShaderParameter> params, const std::string& E_o, const std::string& E_i,
                      const std::string& E_avg, const std::string& note) {
  w.add("// The multiple-scattering lobe f_ms = (1 - E(mu_o)) (1 - E(mu_i)) / (pi (1 - E_avg)) (Kulla & Conty 2017,\n"
        "// \"Revisiting Physically Based Shading at Imageworks\"): add f_ms * n.l (times kulla_conty_fresnel's term\n"
        "// for coloured Fresnel) to the single-scattering lobe; its integral times n.l is 1 - E(mu_o)." + note + "\n",
        1, "kulla_conty_fms", std::move(params),
        "  return (1.0 - " + E_o + ") * (1.0 - " + E_i + ") / (3.14159265 * max(1.0 - " + E_avg + ", 1e-6));\n");
}

/// Kulla & Conty's coloured term F_avg^2 E_avg / (1 - F_avg (1 - E_avg)), of `result` components.
void kulla_conty_fresnel(Writer& w, std::vector<ShaderParameter> params, const std::string& F_avg, const std::string& E_avg, int result) {
  w.add("// The Fresnel term of the multiple-scattering lobe F_avg^2 E_avg / (1 - F_avg (1 - E_avg)) (Kulla & Conty\n"
        "// 2017): multiply kulla_conty_fms by it. F_avg = 2 integral F mu dmu: Schlick's (20 f0 + 1) / 21.\n",
        result, "kulla_conty_fresnel", std::move(params),
        "  return " + F_avg + " * " + F_avg + " * " + E_avg + " / (1.0 - " + F_avg + " * (1.0 - " + E_avg + "));\n");
}

void energy_averages(Writer& w, const Quantities& q) {
  if (const std::optional<std::string> E = albedo_of(w, q, "texel_o")) {
    kulla_conty_lobe(w, {w.texel("texel_o"), w.texel("texel_i"), Writer::scalar("E_avg")}, *E, *albedo_of(w, q, "texel_i"),
                     "E_avg", "\n// texel_o, texel_i: this table at (NoV, r) and (NoL, r); E_avg: an eavg table at r.");
  }
  if (q.E_avg >= 0) {
    const std::string note = q.glass_averages ? "\n// No standard real-time use: the averages of a dielectric's albedos feed Kulla & Conty's dielectric\n"
                                                "// extension, one lobe per side (entering, leaving)."
                                              : "\n// E_o, E_i: an energy table at (NoV, r) and (NoL, r).";
    kulla_conty_lobe(w, {Writer::scalar("E_o"), Writer::scalar("E_i"), w.texel("texel")}, "E_o", "E_i", w.ch("texel", q.E_avg), note);
    if (!q.glass_averages) kulla_conty_fresnel(w, {w.texel("texel"), w.vec3("F_avg")}, "F_avg", w.ch("texel", q.E_avg), 3);
  }
  if (q.F_avg >= 0) kulla_conty_fresnel(w, {w.texel("texel"), Writer::scalar("E_avg")}, w.ch("texel", q.F_avg), "E_avg", 1);
}

void masking(Writer& w, const Quantities& q) {
  if (q.Lambda >= 0) {
    w.add("// The height-correlated masking-shadowing G2 = 1 / (1 + Lambda(v) + Lambda(l)) (Heitz 2014, \"Understanding\n"
          "// the Masking-Shadowing Function in Microfacet-Based BRDFs\", JCGT 3(2), eq. 99): texel_v, texel_l = this\n"
          "// table at (NoV, r) and (NoL, r).\n",
          1, "height_correlated_G2", {w.texel("texel_v"), w.texel("texel_l")},
          "  return 1.0 / (1.0 + " + w.ch("texel_v", q.Lambda) + " + " + w.ch("texel_l", q.Lambda) + ");\n");
  }
  if (q.G1 >= 0) {
    w.add("// The separable masking-shadowing G2 = G1(v) G1(l) (Heitz 2014, eq. 98).\n", 1, "separable_G2",
          {w.texel("texel_v"), w.texel("texel_l")}, "  return " + w.ch("texel_v", q.G1) + " * " + w.ch("texel_l", q.G1) + ";\n");
  }
}

void sheen(Writer& w, const Quantities& q) {
  if (q.sheen < 0) return;
  const std::string E = w.ch("texel", q.sheen);
  w.add("// The albedo scaling of the layer under the sheen, 1 - max(sheen_color) E (KHR_materials_sheen, \"Albedo-scaling\n"
        "// technique\"; Filament's sheenScaling): multiply the base layer by it (for a punctual light the spec takes the\n"
        "// smaller of it at NoV and at NoL). The spec's E is the glTF-fit visibility's (this file says which it holds).\n",
        1, "albedo_scaling", {w.texel("texel"), w.vec3("sheen_color")},
        "  return 1.0 - max(max(sheen_color.r, sheen_color.g), sheen_color.b) * " + E + ";\n");
  w.add("// The pre-integrated sheen of image-based lighting, sheen_color * E (glTF-Sample-Viewer's getIBLRadianceCharlie:\n"
        "// specularLight * sheenColor * brdf; Filament's cloth): multiply the prefiltered radiance (Charlie lobe) by it.\n",
        3, "sheen_ibl", {w.texel("texel"), w.vec3("sheen_color")}, "  return sheen_color * " + E + ";\n");
}

void diffuse_and_glass(Writer& w, const Quantities& q) {
  if (q.Fd >= 0) {
    w.add("// The pre-integrated renormalised Disney diffuse, diffuse_color * Fd (Lagarde & de Rousiers 2014, \"Moving\n"
          "// Frostbite to PBR\", evaluateIBLDiffuse: diffuseColor * preDFG.z): multiply the diffuse irradiance by it.\n",
          3, "diffuse", {w.texel("texel"), w.vec3("diffuse_color")}, "  return diffuse_color * " + w.ch("texel", q.Fd) + ";\n");
  }
  std::string E;
  if (q.glass_E >= 0) E = w.ch("texel", q.glass_E);
  else if (q.glass_E_R >= 0 && q.glass_E_T >= 0) E = parenthesised(w.ch("texel", q.glass_E_R), " + ", w.ch("texel", q.glass_E_T));
  if (E.empty()) return;
  w.add("// The energy-preserving scale 1 / E = 1 + (1 - E) / E of a rough dielectric's single-scattering BSDF (Turquin\n"
        "// 2019 with F = 1 for the whole interface; Blender Cycles' microfacet_ggx_preserve_energy, energy_scale).\n",
        1, "energy_scale", {w.texel("texel")}, "  return 1.0 / " + E + ";\n");
}

}  // namespace

std::vector<ShaderFunction> apply_functions(const Table& t, const Dialect& d, const std::string& id) {
  const Quantities q = quantities_of(t);
  Writer w{t, d, id, {}};
  split_sum(w, q);
  energy_compensation(w, q);
  energy_averages(w, q);
  masking(w, q);
  sheen(w, q);
  diffuse_and_glass(w, q);
  return w.out;
}

}  // namespace brdfbake
