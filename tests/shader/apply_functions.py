#!/usr/bin/env python3
"""Runs the generated GLSL as written, on the CPU: every NAME.glsl under DIR is translated
statement by statement to Python (its functions are straight-line float arithmetic), textureLod
emulated as a GPU reads a texture (bilinear between texel centres, clamp to edge, LOD 0) over the
values shader_samples stored in NAME.json. Fails naming the file, the function and the numbers:
  - NAME_lookup at the arguments of every stored sample (from axis.cpp's own arithmetic) returns
    that sample's stored values: the printed constants put each sample on its texel centre;
  - the apply functions meet identities and closed forms that do not come from the generator:
    specular_albedo = f0 A + f90 B from the channel names, multiscatter_specular(f0 = 1) = 1 and
    equal to its sum over bounces at other f0 (Fdez-Aguera 2019), energy_compensation(f0 = 1) = 1 / E
    (white furnace), kulla_conty_fresnel(F_avg = 1) = 1 and equal to its sum over bounces, 2 pi integral f_ms mu_i dmu_i = 1 - E(mu_o) (Kulla & Conty 2017), F_ms(F_avg =
    1) = 1, height_correlated_G2 from the table's Lambda against the GGX closed form
    2 NoL NoV / (NoL S(NoV) + NoV S(NoL)) (Heitz 2014 eq. 99), KHR_materials_sheen's albedo scaling
    and the glass energy scale at hand-computed values.
Usage: apply_functions.py DIR"""
import json, math, operator, pathlib, re, sys


class Vec:
    """A GLSL vector: component-wise arithmetic with vectors and scalars, swizzles (.x, .rg, ...)
    that read and single components that write."""

    def __init__(self, values):
        object.__setattr__(self, "v", [float(x) for x in values])

    @staticmethod
    def _indices(name):
        for s in ("xyzw", "rgba"):
            if all(c in s for c in name):
                return [s.index(c) for c in name]
        return None

    def __getattr__(self, name):
        idx = Vec._indices(name)
        if idx is None:
            raise AttributeError(name)
        return self.v[idx[0]] if len(idx) == 1 else Vec([self.v[i] for i in idx])

    def __setattr__(self, name, value):
        idx = Vec._indices(name)
        if idx is None or len(idx) != 1:
            raise AttributeError(name)
        self.v[idx[0]] = float(value)

    def __getitem__(self, i):
        return self.v[i]

    def __len__(self):
        return len(self.v)

    def __repr__(self):
        return "vec(" + ", ".join(f"{x:.9g}" for x in self.v) + ")"


def elementwise(f, *args):
    """f over scalars, or component by component when any argument is a Vec."""
    n = max((len(a) for a in args if isinstance(a, Vec)), default=0)
    if not n:
        return f(*args)
    return Vec([f(*(a[i] if isinstance(a, Vec) else a for a in args)) for i in range(n)])


for _name, _op in [("add", operator.add), ("sub", operator.sub), ("mul", operator.mul), ("truediv", operator.truediv)]:
    setattr(Vec, f"__{_name}__", lambda a, b, op=_op: elementwise(op, a, b))
    setattr(Vec, f"__r{_name}__", lambda a, b, op=_op: elementwise(op, b, a))
Vec.__neg__ = lambda a: elementwise(operator.neg, a)


def components(x):
    """A value as a list of floats (a scalar as one)."""
    if isinstance(x, Vec):
        return list(x.v)
    return [float(v) for v in x] if isinstance(x, list) else [float(x)]


class Texture:
    """The table as the GPU holds it: texel (x, y, z) of channel c at data[((z h) + y) w + x][c]."""

    def __init__(self, table):
        self.sizes = [a["size"] for a in table["axes"]] + [1, 1]
        n = len(table["channels"])
        v = table["values"]
        self.data = [v[i:i + n] for i in range(0, len(v), n)]

    def texel(self, x, y, z):
        w, h = self.sizes[0], self.sizes[1]
        return self.data[(z * h + y) * w + x]


def texel_span(t, n):
    """Bilinear taps along one axis of n texels, clamp to edge: [(index, weight), ...]."""
    f = t * n - 0.5
    i = math.floor(f)
    w = f - i
    return [(min(max(i, 0), n - 1), 1 - w), (min(max(i + 1, 0), n - 1), w)]


def textureLod(tex, uv, lod):
    assert lod == 0
    w, h, d = tex.sizes[:3]
    z_taps = texel_span(uv[2], d) if len(uv) > 2 else [(0, 1.0)]
    out = [0.0] * len(tex.data[0])
    for z, wz in z_taps:
        for y, wy in texel_span(uv[1], h):
            for x, wx in texel_span(uv[0], w):
                if wx * wy * wz:
                    out = [o + wx * wy * wz * t for o, t in zip(out, tex.texel(x, y, z))]
    return Vec(out + [0.0] * (4 - len(out)))


def splat(n):
    return lambda *v: Vec(list(v) * n if len(v) == 1 else v)


GLSL = {
    "Vec": Vec, "textureLod": textureLod,
    "sqrt": lambda x: elementwise(math.sqrt, x),
    "clamp": lambda v, lo, hi: elementwise(lambda a, b, c: min(max(a, b), c), v, lo, hi),
    "max": lambda a, b: elementwise(max, a, b), "min": lambda a, b: elementwise(min, a, b),
    "mix": lambda a, b, t: a + (b - a) * t,
    "vec2": splat(2), "vec3": splat(3), "vec4": splat(4),
}
FUNCTION = re.compile(r"^(\w+) (\w+)\(([^)]*)\) \{\n(.*?)^\}", re.S | re.M)


def python_statement(line):
    """One GLSL statement of the generated code as Python."""
    line = line.split("//")[0].strip()
    if not line:
        return None
    m = re.fullmatch(r"(vec[234]) (\w+);", line)
    if m:
        return f"{m[2]} = Vec([0.0] * {m[1][-1]})"
    m = re.fullmatch(r"(?:float|vec[234]) (\w+) = (.*);", line)
    if m:
        return f"{m[1]} = {m[2]}"
    m = re.fullmatch(r"return (.*);", line) or re.fullmatch(r"([\w.]+ = .*);", line)
    if not m:
        raise ValueError("not a statement of the generated code: " + line)
    return ("return " if line.startswith("return") else "") + m[1]


def load_functions(code):
    """The file's functions as Python callables, by name."""
    env = dict(GLSL)
    for _, name, params, body in FUNCTION.findall(code):
        names = [p.split()[-1] for p in params.split(",") if p.strip()]
        lines = [s for s in map(python_statement, body.splitlines()) if s]
        exec(f"def {name}({', '.join(names)}):\n" + "".join(f"    {s}\n" for s in lines), env)
    return env


class Checker:
    def __init__(self):
        self.failures, self.checks = [], 0

    def near(self, where, got, want, tol):
        self.checks += 1
        got, want = components(got), components(want)
        if len(got) != len(want) or any(abs(g - w) > tol for g, w in zip(got, want)):
            self.failures.append(f"{where}: got {got}, expected {want} (tolerance {tol:.3g})")


def lookup_arguments(table):
    """Per stored sample index (one per axis), the lookup's arguments in the contract's order."""
    order = {"mu": 0, "alpha": 1, "eta": 2, "IOR": 2, "F0": 2}
    axes = sorted(range(len(table["axes"])), key=lambda k: order[table["axes"][k]["parameter"]])
    return lambda index: [table["axes"][k]["arguments"][index[k]] for k in axes]


def check_lookup(check, path, table, fns, tex, lookup):
    args_of = lookup_arguments(table)
    sizes = [a["size"] for a in table["axes"]] + [1, 1]
    w, h, d = sizes[:3]
    for z in range(d):
        for y in range(h):
            for x in range(w):
                index = (x, y, z)[: len(table["axes"])]
                near = [abs(v) for k in range(max(z - 1, 0), min(z + 2, d)) for j in range(max(y - 1, 0), min(y + 2, h))
                        for i in range(max(x - 1, 0), min(x + 2, w)) for v in tex.texel(i, j, k)]
                got = fns[lookup](tex, *args_of(index))
                check.near(f"{path} {lookup} at stored sample {index}", got, tex.texel(x, y, z), 1e-6 * (1 + max(near)))


def albedo(table, texel):
    """E of a texel by the channel names: E, or A + B."""
    ch = table["channels"]
    t = components(texel)
    return t[ch.index("E")] if "E" in ch else t[ch.index("A")] + t[ch.index("B")]


def check_apply(check, path, table, fns, tex, lookup, prefix):
    ch = table["channels"]
    two_d = [a["parameter"] for a in table["axes"]][:2] in (["mu", "alpha"], ["alpha", "mu"]) and len(table["axes"]) == 2
    one = Vec([1.0, 1.0, 1.0])
    if two_d:
        for nov, r in [(0.3, 0.5), (0.9, 0.8), (0.05, 1.0)]:
            texel = fns[lookup](tex, nov, r)
            if prefix + "multiscatter_specular" in fns:
                check.near(f"{path} multiscatter_specular(f0 = 1) at NoV {nov}, r {r}", fns[prefix + "multiscatter_specular"](texel, one), one, 1e-12)
                check_multiscatter_series(check, path, table, fns[prefix + "multiscatter_specular"], texel)
            if prefix + "specular_albedo" in fns:
                check_split_sum(check, path, table, fns[prefix + "specular_albedo"], texel)
            if prefix + "energy_compensation" in fns:
                E = albedo(table, texel)
                check.near(f"{path} energy_compensation(f0 = 1) * E", fns[prefix + "energy_compensation"](texel, one) * E, one, 1e-12)
        if prefix + "kulla_conty_fms" in fns and ("E" in ch or "A" in ch):
            check_kulla_conty(check, path, table, fns, tex, lookup, prefix)
        if prefix + "height_correlated_G2" in fns and table["kind"] == "g1" and table["distribution"] == "ggx":
            check_g2(check, path, table, fns, tex, lookup, prefix)
        if table["kind"] in ("dfg", "energy") and table["distribution"] == "ggx" and table["masking"] == "height-correlated":
            check_albedo_at_alpha_one(check, path, table, fns, tex, lookup)
    if table["kind"] == "eavg" and axis_arguments(table, "alpha")[-1] == 1.0:
        # E_avg(alpha = 1) = (4/3)(1 - ln 2) (math.md section 6), on grids with a sample at r = 1.
        check.near(f"{path} E_avg(alpha 1)", fns[lookup](tex, 1.0), (4 / 3) * (1 - math.log(2)), table["error_estimate"] + 1e-6)
    if prefix + "kulla_conty_fresnel" in fns and "E_avg" in ch:
        texel = fns[lookup](tex, 0.5)
        F = fns[prefix + "kulla_conty_fresnel"]
        check.near(f"{path} kulla_conty_fresnel(F_avg = 1)", F(texel, one), one, 1e-12)
        # The closed form is the sum over bounces k >= 0 of F_avg^2 E_avg (F_avg (1 - E_avg))^k.
        E_avg = components(texel)[ch.index("E_avg")]
        F_avg = Vec([0.05, 0.5, 0.9])
        series = [sum(f * f * E_avg * (f * (1 - E_avg)) ** k for k in range(2000)) for f in F_avg.v]
        check.near(f"{path} kulla_conty_fresnel against the sum over bounces", F(texel, F_avg), series, 1e-12)
    if prefix + "albedo_scaling" in fns:
        texel = Vec([0.4] * len(ch)) if len(ch) > 1 else 0.4
        for colour in ([0.5, 0.2, 0.3], [0.2, 0.5, 0.3], [0.2, 0.3, 0.5]):
            check.near(f"{path} albedo_scaling(E = 0.4, sheen {colour})", fns[prefix + "albedo_scaling"](texel, Vec(colour)), 0.8, 1e-12)
    if prefix + "energy_scale" in fns:
        texel = Vec([0.3, 0.5, 0.8][: len(ch)]) if len(ch) > 1 else 0.8
        check.near(f"{path} energy_scale(E = 0.8)", fns[prefix + "energy_scale"](texel), 1.25, 1e-12)


def scale_bias(table, texel):
    """(A, B) of a texel by the channel names: A, or E - B (Filament's layout)."""
    ch, t = table["channels"], components(texel)
    B = t[ch.index("B")]
    return (t[ch.index("A")] if "A" in ch else t[ch.index("E")] - B), B


def check_split_sum(check, path, table, specular_albedo, texel):
    """f0 A + f90 B from the channel names (Karis 2013); Filament's two-argument form has f90 = 1."""
    A, B = scale_bias(table, texel)
    f0, f90 = Vec([0.04, 0.5, 0.9]), Vec([1.0, 0.7, 0.2])
    two = specular_albedo.__code__.co_argcount == 2
    got = specular_albedo(texel, f0) if two else specular_albedo(texel, f0, f90)
    check.near(f"{path} specular_albedo against f0 A + f90 B", got, [f * A + (1.0 if two else g) * B for f, g in zip(f0.v, f90.v)], 1e-12)


def check_multiscatter_series(check, path, table, multiscatter_specular, texel):
    """Fdez-Aguera's form summed bounce by bounce: FssEss sum_k (Ems F_avg)^k, F_avg = (20 f0 + 1) / 21."""
    A, B = scale_bias(table, texel)
    Ems = 1 - (A + B)
    want = []
    for f0 in (0.04, 0.5, 0.9):
        F_avg = (20 * f0 + 1) / 21
        want.append(sum((f0 * A + B) * (Ems * F_avg) ** k for k in range(2000)))
    check.near(f"{path} multiscatter_specular against the sum over bounces", multiscatter_specular(texel, Vec([0.04, 0.5, 0.9])), want, 1e-12)


def check_kulla_conty(check, path, table, fns, tex, lookup, prefix):
    """2 pi integral_0^1 f_ms(mu_o, mu_i) mu_i dmu_i = 1 - E(mu_o), E_avg = 2 integral E mu dmu, by
    the same midpoint rule on the table's own lookups at r = 0.7 (the identity is exact for any E)."""
    n, r = 400, 0.7
    mus = [(i + 0.5) / n for i in range(n)]
    texels = [fns[lookup](tex, mu, r) for mu in mus]
    E = [albedo(table, t) for t in texels]
    E_avg = 2 * sum(e * mu for e, mu in zip(E, mus)) / n
    fms = fns[prefix + "kulla_conty_fms"]
    for o in (40, 200, 390):
        integral = 2 * math.pi * sum(fms(texels[o], texels[i], E_avg) * mus[i] for i in range(n)) / n
        check.near(f"{path} kulla_conty_fms: 2 pi integral f_ms mu_i dmu_i at mu_o {mus[o]:.4f}", integral, 1 - E[o], 1e-9)


def axis_arguments(table, parameter):
    return next(a["arguments"] for a in table["axes"] if a["parameter"] == parameter)


def check_albedo_at_alpha_one(check, path, table, fns, tex, lookup):
    """E(mu, alpha = 1) = 1 - mu ln(1 + 1/mu) (height-correlated GGX, math.md section 6), where the
    table has a sample at r = 1 (node grids), through the lookup at its stored arguments."""
    if axis_arguments(table, "alpha")[-1] != 1.0:
        return
    for mu in axis_arguments(table, "mu"):
        want = 1 - mu * math.log1p(1 / mu) if mu > 0 else 1.0
        got = albedo(table, fns[lookup](tex, mu, 1.0))
        check.near(f"{path} E(mu {mu:.4g}, alpha 1) against 1 - mu ln(1 + 1/mu)", got, want, table["error_estimate"] + 1e-6)


def check_g2(check, path, table, fns, tex, lookup, prefix):
    """G2 from the table's Lambda at stored samples against the GGX closed form (Heitz 2014 eq. 99 in
    Filament's folded form, math.md section 1)."""
    mus, rs = axis_arguments(table, "mu"), axis_arguments(table, "alpha")
    for nov, nol, r in [(mus[3], mus[6], rs[4]), (mus[7], mus[2], rs[7]), (mus[5], mus[5], rs[1])]:
        a2 = r ** 4
        s = lambda mu: math.sqrt(mu * mu * (1 - a2) + a2)
        want = 2 * nol * nov / (nol * s(nov) + nov * s(nol))
        got = fns[prefix + "height_correlated_G2"](fns[lookup](tex, nov, r), fns[lookup](tex, nol, r))
        check.near(f"{path} height_correlated_G2 at NoV {nov:.4g}, NoL {nol:.4g}, r {r:.4g} (GGX closed form)", got, want,
                   4 * table["error_estimate"] + 1e-6)


def main(root):
    check = Checker()
    files = sorted(pathlib.Path(root).rglob("*.glsl"))
    for path in files:
        table = json.loads(path.with_suffix(".json").read_text())
        fns = load_functions(path.read_text())
        lookup = next(n for n in fns if n.endswith("_lookup") and callable(fns[n]))
        prefix = lookup[: -len("lookup")]
        tex = Texture(table)
        check_lookup(check, path, table, fns, tex, lookup)
        check_apply(check, path, table, fns, tex, lookup, prefix)
    for f in check.failures[:50]:
        print("FAILED:", f)
    print(f"{len(files)} files, {check.checks} checks, {len(check.failures)} failed")
    return 1 if check.failures or not files else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
