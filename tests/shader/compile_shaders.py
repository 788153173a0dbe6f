#!/usr/bin/env python3
"""Compiles every wrapper shader_samples wrote under DIR and fails naming the file and the step:
  NAME.es.frag   glslangValidator as GLSL ES 3.00 (its #version 300 es line)
  NAME.vk.frag   glslangValidator -V (GLSL 4.50 to SPIR-V), then spirv-cross --msl
  NAME.ps.hlsl   glslangValidator -D -V -e main -S frag (HLSL to SPIR-V), then spirv-cross --msl
Every NAME.glsl and NAME.hlsl must have its wrappers (a file left out is a failure, not a pass).
Usage: compile_shaders.py GLSLANGVALIDATOR SPIRV_CROSS DIR"""
import pathlib, subprocess, sys


def run(step, args, failures, source):
    """Runs one tool (an argument vector, no shell); records a failure with its output."""
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        failures.append(f"{source}: {step} failed (exit {r.returncode}):\n{r.stdout}{r.stderr}")
    return r.returncode == 0


def steps(glslang, cross, wrapper):
    """The (step, argument vector) pairs of one wrapper, in order."""
    name = wrapper.name
    if name.endswith(".es.frag"):
        return [("GLSL ES 3.00 (glslangValidator)", [glslang, str(wrapper)])]
    spv = wrapper.with_suffix(wrapper.suffix + ".spv")
    msl = wrapper.with_suffix(wrapper.suffix + ".metal")
    if name.endswith(".vk.frag"):
        compile_step = ("GLSL 4.50 to SPIR-V (glslangValidator -V)", [glslang, "-V", "-o", str(spv), str(wrapper)])
    else:
        compile_step = ("HLSL to SPIR-V (glslangValidator -D -V -e main -S frag)",
                        [glslang, "-D", "-V", "-e", "main", "-S", "frag", "-o", str(spv), str(wrapper)])
    return [compile_step, ("SPIR-V to MSL (spirv-cross --msl)", [cross, "--msl", "--output", str(msl), str(spv)])]


def main(glslang, cross, root):
    root = pathlib.Path(root)
    failures, compiled = [], 0
    generated = sorted(list(root.rglob("*.glsl")) + list(root.rglob("*.hlsl")))
    generated = [g for g in generated if not g.name.endswith(".ps.hlsl")]
    if not generated:
        failures.append(f"{root}: no generated .glsl or .hlsl file")
    for code in generated:
        ends = [".es.frag", ".vk.frag"] if code.suffix == ".glsl" else [".ps.hlsl"]
        wrappers = [code.parent / (code.stem + end) for end in ends]
        for wrapper in wrappers:
            if not wrapper.exists():
                failures.append(f"{code}: no wrapper {wrapper.name}")
                continue
            for step, args in steps(glslang, cross, wrapper):
                if not run(step, args, failures, f"{code} ({wrapper.name})"):
                    break
                compiled += 1
    for f in failures:
        print("FAILED:", f)
    print(f"{len(generated)} generated files, {compiled} compile steps passed, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 4:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(*sys.argv[1:]))
