#!/usr/bin/python3
"""Side-by-side benchmark: Helix against Blender Cycles on the same wires (issue 9).

One benchmark description (BENCH below: camera, one rectangular area light, floor, dim
uniform world, metallic/roughness materials, filter, bounces) is turned into both a Helix
scene (TOML, which includes the cable of rope6x7.toml) and a Cycles scene (JSON, built by
cycles_scene.py inside Blender). Cycles gets the wires from `helix export` of that very
scene, so both renderers draw the same centerlines and radii by construction.

Each renderer is compared with its own high-sample reference (rendered once, cached in
--out by scene hash and spp); the error is relMSE = mean over pixels and RGB of
(x - r)^2 / (r^2 + 0.01). Printed: seconds and relMSE per spp, the efficiency ratio
(Cycles relMSE x s) / (Helix relMSE x s) (> 1: Helix is more efficient), the error split
by region (rope / floor, from Helix's id.element AOV) and into grey vs chroma, and the time
to a target relMSE from a log-log fit. See README.md beside this file.

A benchmark, not a test: without Blender it prints "skipped: blender not found" and exits 0
(unless --helix-only). Needs /usr/bin/python3 with numpy and OpenImageIO
(apt-get install blender python3-openimageio python3-numpy).
"""
import argparse
import hashlib
import json
import math
import os
import shutil
import subprocess
import sys
import time
import tomllib
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[2]
CYCLES_SCRIPT = HERE / "cycles_scene.py"
CABLE_FILE = HERE / "rope6x7.toml"

# ---------------------------------------------------------------------------------------
# The benchmark description: the single source of both scenes. World units: mm, z up.
# These are the numbers of the ../shared/bench harness (issue 9), so results stay comparable.
# ---------------------------------------------------------------------------------------
BENCH = {
    "camera": {"eye": [35.0, -100.0, 60.0], "target": [0.0, 0.0, 10.0], "up": [0.0, 0.0, 1.0],
               "fov_h_deg": 32.0},  # HORIZONTAL field of view (Cycles' sensor_fit HORIZONTAL)
    # One-sided Lambertian rectangle. Radiance 3.8889 is what Cycles emits for the 0.35 W,
    # 0.15 x 0.15 m light of the harness: Cycles' area light radiance is P / (4 A) (measured:
    # a camera looking at the light reads 3.8889), not P / (pi A).
    "light": {"center": [-50.0, -60.0, 150.0], "target": [0.0, 0.0, 10.0], "up": [0.0, 0.0, 1.0],
              "size": [150.0, 150.0], "radiance": 0.35 / (4 * 0.15 * 0.15)},
    # A plain floor at the cable's lowest point (Helix's `backdrop.shape = "floor"`),
    # Lambertian albedo (Cycles: a Diffuse BSDF, not a principled one).
    "floor": {"albedo": [0.8, 0.8, 0.8]},
    "world": [0.08, 0.08, 0.08],  # uniform radiance, seen by the camera
    # Per material name used in CABLE_FILE. Helix: the measured conductor `helix_base` with
    # isotropic GGX alpha = roughness^2 (Cycles' principled mapping); Cycles: principled
    # metallic, base_color = the normal-incidence reflectance of that conductor's n, k in
    # linear Rec.709 (conductor_base_color), unless a base_color is given here. (The
    # harness used 0.56, 0.57, 0.58, which made Cycles' rope ~10% brighter than Helix's
    # iron: F0 0.50..0.53.)
    "materials": {
        "steel_outer": {"helix_base": "steel", "metallic": 1.0, "roughness": 0.25},
        "steel_core": {"helix_base": "steel", "metallic": 1.0, "roughness": 0.35},
    },
    # Cycles' default pixel filter: Blackman-Harris 1.5 px wide = Helix radius 0.75 px.
    "filter_width_px": 1.5,
    "max_bounces": 8,
}

EPS = 0.01           # relMSE denominator offset
REF_SEED = 7919      # references use other seeds than the test renders (0)
LUMA = (0.2126, 0.7152, 0.0722)


# --------------------------------------------------------------------------- scenes
def helix_vertical_fov(fov_h_deg, width, height):
    return math.degrees(2 * math.atan(math.tan(math.radians(fov_h_deg) / 2) * height / width))


def toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(float(v)) if isinstance(v, float) else str(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    raise TypeError(v)


def helix_scene_text(bench, cable_file, width, height):
    """The Helix scene of the benchmark; the cable comes from cable_file (an include)."""
    c, L = bench["camera"], bench["light"]
    lines = [
        "# Written by tests/bench/side_by_side/side_by_side.py from its benchmark description.",
        f"include = [{toml_value(str(cable_file))}]",
        "",
    ]
    for name, m in bench["materials"].items():
        if m["metallic"] != 1.0:
            raise SystemExit(f"material {name}: only metals (metallic = 1) are mapped to Helix")
        lines += [f"[materials.{name}]", f"base = {toml_value(m['helix_base'])}", 'default_finish = "bench"',
                  f"finish.bench = {{ alpha = {m['roughness'] ** 2!r} }}  # principled roughness^2", ""]
    lines += [
        "[camera]", 'projection = "perspective"',
        f"look_at = {{ eye = {toml_value(c['eye'])}, target = {toml_value(c['target'])}, up = {toml_value(c['up'])} }}",
        f"fov = {helix_vertical_fov(c['fov_h_deg'], width, height)!r}  # vertical; Cycles' {c['fov_h_deg']} deg is horizontal",
        "f_stop = 0", "",
        "[[lights]]", 'type = "rect"',
        f"position = {toml_value(L['center'])}", f"target = {toml_value(L['target'])}", f"up = {toml_value(L['up'])}",
        f"width = {L['size'][0]!r}", f"height = {L['size'][1]!r}", f"intensity = {L['radiance']!r}",
        "two_sided = false", "spread = 90", "visible = false", "",
        "[environment]", f"color = {toml_value(bench['world'])}", "intensity = 1.0", "visible = true", "",
        "[studio]", 'preset = "none"', "",
        "[backdrop]", 'mode = "visible"', 'shape = "floor"', f"color = {toml_value(bench['floor']['albedo'])}",
        "floor_offset = 0", "",
        "[render]", "spp = 64", f"max_depth = {bench['max_bounces']}", "clamp = 0", "noise_threshold = 0", "seed = 0",
        'filter = "blackman_harris"', f"filter_radius = {bench['filter_width_px'] / 2!r}", "",
        "[output]", f"width = {width}", f"height = {height}", 'formats = ["exr"]', "exr_half = false", "",
    ]
    return "\n".join(lines)


def conductor_base_color(material_file):
    """Linear Rec.709 normal-incidence reflectance F0 = ((n-1)^2 + k^2) / ((n+1)^2 + k^2)
    of a Helix conductor (materials/NAME.toml), integrated against the CIE 1931 colour
    matching functions (the analytic fit of Wyman, Sloan & Shirley 2013, JCGT 2(2)) and
    normalised so that F0 = 1 gives (1, 1, 1)."""
    import numpy as np
    with open(material_file, "rb") as f:
        m = tomllib.load(f)
    if m.get("model") != "conductor" or "optics" not in m:
        raise SystemExit(f"{material_file}: not a conductor with optics")
    o = m["optics"]
    lam = np.arange(380.0, 781.0, 1.0)
    n = np.interp(lam, o["wavelength_nm"], o["n"])
    k = np.interp(lam, o["wavelength_nm"], o["k"])
    f0 = ((n - 1) ** 2 + k ** 2) / ((n + 1) ** 2 + k ** 2)

    def g(mu, s1, s2):
        return np.exp(-0.5 * ((lam - mu) / np.where(lam < mu, s1, s2)) ** 2)
    cmf = np.stack([1.056 * g(599.8, 37.9, 31.0) + 0.362 * g(442.0, 16.0, 26.7) - 0.065 * g(501.1, 20.4, 26.2),
                    0.821 * g(568.8, 46.9, 40.5) + 0.286 * g(530.9, 16.3, 31.1),
                    1.217 * g(437.0, 11.8, 36.0) + 0.681 * g(459.0, 26.0, 13.8)])
    xyz_to_rgb = np.array([[3.2406, -1.5372, -0.4986], [-0.9689, 1.8758, 0.0415], [0.0557, -0.2040, 1.0570]])
    rgb = xyz_to_rgb @ (cmf @ f0)
    white = xyz_to_rgb @ cmf.sum(axis=1)
    return [round(float(c), 4) for c in rgb / white]


def cable_to_world(cable_file):
    """(origin, x, y, z) of the cable frame in the world, as Helix's cable_to_world
    (src/render/transform.h): z = axis, y = up made orthogonal, x = y cross z."""
    import numpy as np
    with open(cable_file, "rb") as f:
        cable = tomllib.load(f).get("cable", {})
    z = np.array(cable.get("axis", [1, 0, 0]), float)
    z /= np.linalg.norm(z)
    y = np.array(cable.get("up", [0, 0, 1]), float)
    y = y - z * y.dot(z)
    y /= np.linalg.norm(y)
    return np.array(cable.get("position", [0, 0, 0]), float), np.cross(y, z), y, z


def cycles_scene(bench, wires_json, cable_file, width, height):
    """The Cycles scene (metres) from the description and Helix's exported centerlines
    (cable frame, mm). Returns (scene dict, floor z in mm)."""
    import numpy as np
    mm = 1e-3
    origin, X, Y, Z = cable_to_world(cable_file)
    wires, lowest = [], math.inf
    for w in wires_json["wires"]:
        p = np.array([s["p"] for s in w["samples"]], float)
        world = origin + np.outer(p[:, 0], X) + np.outer(p[:, 1], Y) + np.outer(p[:, 2], Z)
        lowest = min(lowest, float(world[:, 2].min()) - w["radius"])
        if w["material"] not in bench["materials"]:
            raise SystemExit(f"wire {w['path']}: material {w['material']!r} is not in the benchmark description")
        wires.append({"points": (world * mm).round(8).tolist(), "radius": w["radius"] * mm, "material": w["material"]})
    # Helix puts the plain floor at the cable's lowest point (bounds of the wires).
    floor_z = lowest
    c, L = bench["camera"], bench["light"]
    area_m2 = L["size"][0] * L["size"][1] * mm * mm
    scene = {
        "units": "m",
        "wires": wires,
        "materials": {k: {"base_color": v.get("base_color") or
                          conductor_base_color(REPO / "materials" / f"{v['helix_base']}.toml"),
                          "metallic": v["metallic"], "roughness": v["roughness"]}
                      for k, v in bench["materials"].items()},
        "camera": {"eye": [x * mm for x in c["eye"]], "target": [x * mm for x in c["target"]],
                   "up": c["up"], "fov_h_deg": c["fov_h_deg"]},
        "light": {"center": [x * mm for x in L["center"]], "target": [x * mm for x in L["target"]], "up": L["up"],
                  "size": [s * mm for s in L["size"]], "power_w": L["radiance"] * 4 * area_m2},
        "floor": {"z": floor_z * mm, "albedo": bench["floor"]["albedo"], "half_size": 50.0},
        "world": bench["world"],
        "render": {"width": width, "height": height, "filter_width_px": bench["filter_width_px"],
                   "max_bounces": bench["max_bounces"]},
    }
    return scene, floor_z


def digest(*parts):
    h = hashlib.sha256()
    for p in parts:
        h.update(p if isinstance(p, bytes) else str(p).encode())
        h.update(b"\0")
    return h.hexdigest()[:12]


# --------------------------------------------------------------------------- renderers
def run(cmd, what):
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if proc.returncode != 0:
        sys.stderr.write(proc.stdout[-4000:] + proc.stderr[-4000:])
        raise SystemExit(f"{what} failed (exit {proc.returncode}): {' '.join(map(str, cmd))}")
    return proc


class Helix:
    name = "Helix"

    def __init__(self, exe, scene, threads):
        self.exe, self.scene, self.threads = exe, scene, threads

    def render(self, out_exr, spp, seed, noise_threshold=0.0):
        cmd = [self.exe, "render", str(self.scene), "-o", str(out_exr), "--json", "-q", "--spp", str(spp),
               "--seed", str(seed), "--threads", str(self.threads)]
        if noise_threshold > 0:
            cmd += ["--noise-threshold", str(noise_threshold), "--set", f"render.min_spp={min(16, spp)}"]
        proc = run(cmd, "helix render")
        summary = json.loads(proc.stdout.strip().splitlines()[-1])
        return summary["render_time_s"], summary["samples_per_pixel"]


class Cycles:
    name = "Cycles"

    def __init__(self, blender, scene_json, threads):
        self.blender, self.scene_json, self.threads = blender, scene_json, threads

    def render(self, out_exr, spp, seed, noise_threshold=0.0):
        cmd = [self.blender, "-b", "--factory-startup", "--python", str(CYCLES_SCRIPT), "--",
               str(self.scene_json), str(out_exr), "--spp", str(spp), "--seed", str(seed),
               "--threads", str(self.threads)]
        proc = run(cmd, "blender")
        lines = [l for l in proc.stdout.splitlines() if l.startswith("HELIX_BENCH ")]
        if not lines or not Path(out_exr).exists():
            sys.stderr.write(proc.stdout[-4000:] + proc.stderr[-4000:])
            raise SystemExit("cycles_scene.py did not render")
        return json.loads(lines[-1][len("HELIX_BENCH "):])["render_s"], float(spp)


# --------------------------------------------------------------------------- metrics
def load_rgb(path):
    import OpenImageIO as oiio
    buf = oiio.ImageBuf(str(path))
    if buf.has_error:
        raise SystemExit(f"cannot read {path}: {buf.geterror()}")
    return buf.get_pixels(oiio.FLOAT)[..., :3].astype("float64")


def load_channel(path, name):
    import OpenImageIO as oiio
    buf = oiio.ImageBuf(str(path))
    names = list(buf.spec().channelnames)
    if name not in names:
        raise SystemExit(f"{path} has no {name} channel")
    return buf.get_pixels(oiio.FLOAT)[..., names.index(name)]


def error_split(x, r, rope):
    """relMSE and its parts. Region split: the same per-pixel relMSE averaged over the
    rope pixels / floor pixels; 'share' = fraction of the total error from the floor.
    Grey vs chroma: the per-pixel error e = x - r is split orthogonally into its grey part
    (mean over RGB, times (1,1,1)) and the rest (chroma); both measured against the same
    per-pixel denominator mean(r)^2 + 0.01, so that grey + chroma = the whole (this total is
    within a few % of relMSE on this nearly grey scene)."""
    import numpy as np
    per_pixel = ((x - r) ** 2 / (r ** 2 + EPS)).mean(axis=2)
    e = x - r
    grey = e.mean(axis=2)
    den = r.mean(axis=2) ** 2 + EPS
    grey_err = (grey ** 2 / den).mean()
    chroma_err = (((e - grey[..., None]) ** 2).mean(axis=2) / den).mean()
    return {
        "relmse": float(per_pixel.mean()),
        "rope": float(per_pixel[rope].mean()) if rope.any() else float("nan"),
        "floor": float(per_pixel[~rope].mean()) if (~rope).any() else float("nan"),
        "floor_share": float(per_pixel[~rope].sum() / max(per_pixel.sum(), 1e-30)),
        "chroma_share": float(chroma_err / max(grey_err + chroma_err, 1e-30)),
    }


def fit_time_to(points, target):
    """Fit relMSE = c t^slope through (seconds, relMSE) in log-log; time at target."""
    import numpy as np
    pts = [(t, e) for t, e in points if t > 0 and e > 0]
    if len(pts) < 2:
        return float("nan"), float("nan")
    slope, icpt = np.polyfit(np.log([p[0] for p in pts]), np.log([p[1] for p in pts]), 1)
    if slope >= 0:
        return float("nan"), float(slope)
    return float(math.exp((math.log(target) - icpt) / slope)), float(slope)


def write_preview(exrs, png):
    """The EXRs side by side as one sRGB PNG (same transform for both renderers)."""
    import OpenImageIO as oiio
    bufs = [oiio.ImageBufAlgo.channels(oiio.ImageBuf(str(p)), (0, 1, 2)) for p in exrs]
    w, h = bufs[0].spec().width, bufs[0].spec().height
    out = oiio.ImageBuf(oiio.ImageSpec(w * len(bufs) + 4 * (len(bufs) - 1), h, 3, oiio.FLOAT))
    for i, b in enumerate(bufs):
        oiio.ImageBufAlgo.paste(out, i * (w + 4), 0, 0, 0, b)
    out = oiio.ImageBufAlgo.colorconvert(out, "linear", "sRGB")
    out.write(str(png), "uint8")


# --------------------------------------------------------------------------- main
def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("--helix", default=str(REPO / "build/release/src/cli/helix"), help="helix executable")
    p.add_argument("--blender", default="blender", help="blender executable (name on PATH or path)")
    p.add_argument("--spp", default="16,64,256", help="comma-separated sample counts")
    p.add_argument("--ref-spp", type=int, default=1024, help="samples of each renderer's reference")
    p.add_argument("--threads", type=int, default=2, help="render threads, both renderers")
    p.add_argument("--width", type=int, default=480)
    p.add_argument("--height", type=int, default=270)
    p.add_argument("--out", default=str(REPO / "out/side_by_side"), help="output folder (renders, cached references)")
    p.add_argument("--reuse-refs", action="store_true", help="reuse cached references of the same scene hash and spp")
    p.add_argument("--adaptive", type=float, default=0.0, metavar="THRESHOLD",
                   help="also render Helix adaptively (--noise-threshold THRESHOLD, the spp list as caps) and "
                        "report its time to uniform 64 spp's relMSE")
    p.add_argument("--target", type=float, default=0.01, help="relMSE target of the time-to-target fit")
    p.add_argument("--helix-only", action="store_true", help="Helix only (no Blender needed)")
    a = p.parse_args(argv)
    a.spp = sorted({int(s) for s in a.spp.split(",") if s.strip()})
    if not a.spp or min(a.spp) < 1:
        p.error("--spp: positive sample counts, e.g. 16,64,256")
    return a


def fmt(v, spec):
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else format(v, spec)


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    blender = None if args.helix_only else shutil.which(args.blender)
    if not args.helix_only and blender is None:
        print("skipped: blender not found (apt-get install blender; or run with --helix-only)")
        return 0
    try:
        import numpy as np
        import OpenImageIO  # noqa: F401
    except ImportError as e:
        print(f"skipped: {e.name} not found for {sys.executable} (apt-get install python3-openimageio python3-numpy)")
        return 0
    helix_exe = Path(args.helix).resolve()
    if not helix_exe.is_file():
        raise SystemExit(f"helix not found at {helix_exe} (build it: make build, or pass --helix)")

    out = Path(args.out).resolve()
    for d in ("helix", "cycles", "refs"):
        (out / d).mkdir(parents=True, exist_ok=True)

    # 1. the two scenes from the one description
    helix_scene = out / "helix" / "scene.toml"
    helix_scene.write_text(helix_scene_text(BENCH, CABLE_FILE, args.width, args.height))
    wires_path = out / "helix" / "wires.json"
    # Cable frame: cycles_scene() places the wires itself (export defaults to world space).
    run([str(helix_exe), "export", str(helix_scene), "--frame", "cable", "-o", str(wires_path)], "helix export")
    wires = json.loads(wires_path.read_text())
    cy_scene, floor_z = cycles_scene(BENCH, wires, CABLE_FILE, args.width, args.height)
    cy_path = out / "cycles" / "scene.json"
    cy_path.write_text(json.dumps(cy_scene))
    materials_text = b"".join((REPO / "materials" / f"{m['helix_base']}.toml").read_bytes()
                              for m in BENCH["materials"].values())
    keys = {"Helix": digest(helix_scene.read_bytes(), CABLE_FILE.read_bytes(), materials_text),
            "Cycles": digest(cy_path.read_bytes(), CYCLES_SCRIPT.read_bytes())}
    print(f"scene: {len(wires['wires'])} wires from `helix export`, {args.width}x{args.height}, "
          f"floor z = {floor_z:.3f} mm, {args.threads} threads; keys Helix {keys['Helix']} Cycles {keys['Cycles']}")
    print("Cycles base colours: " + ", ".join(f"{k} {v['base_color']}" for k, v in cy_scene["materials"].items()))

    renderers = [Helix(str(helix_exe), helix_scene, args.threads)]
    if not args.helix_only:
        renderers.insert(0, Cycles(blender, cy_path, args.threads))

    # 2. references (cached) and 3. the timed renders
    refs, results = {}, {}
    for R in renderers:
        tag = R.name.lower()
        ref = out / "refs" / f"{tag}-{keys[R.name]}-{args.ref_spp}spp.exr"
        if args.reuse_refs and ref.exists():
            print(f"{R.name}: reference {ref.name} (cached)")
        else:
            print(f"{R.name}: rendering the {args.ref_spp} spp reference ...", flush=True)
            t, _ = R.render(ref, args.ref_spp, REF_SEED)
            print(f"{R.name}: reference {ref.name} in {t:.1f} s")
        refs[R.name] = ref
    rope = load_channel(refs["Helix"], "id.element") >= 0  # the same pixels in both (same view)

    for R in renderers:
        r = load_rgb(refs[R.name])
        results[R.name] = {}
        for spp in args.spp:
            exr = out / R.name.lower() / f"spp{spp}.exr"
            t, _ = R.render(exr, spp, 0)
            results[R.name][spp] = {"s": t, **error_split(load_rgb(exr), r, rope)}
            print(f"  {R.name} {spp:5d} spp: {t:7.2f} s  relMSE {results[R.name][spp]['relmse']:.5f}", flush=True)

    adaptive = []
    if args.adaptive > 0:
        r = load_rgb(refs["Helix"])
        for cap in args.spp:
            exr = out / "helix" / f"adaptive{cap}.exr"
            t, spp_mean = renderers[-1].render(exr, cap, 0, args.adaptive)
            adaptive.append({"cap": cap, "mean_spp": spp_mean, "s": t, **error_split(load_rgb(exr), r, rope)})

    # 4. report
    have_cycles = "Cycles" in results
    print()
    print("| spp | Cycles s | Cycles relMSE | Helix s | Helix relMSE | efficiency ratio |")
    print("|---|---|---|---|---|---|")
    for spp in args.spp:
        h = results["Helix"][spp]
        c = results["Cycles"][spp] if have_cycles else None
        ratio = (c["relmse"] * c["s"]) / (h["relmse"] * h["s"]) if c and h["relmse"] * h["s"] > 0 else None
        print(f"| {spp} | {fmt(c and c['s'], '.2f')} | {fmt(c and c['relmse'], '.5f')} | {h['s']:.2f} | "
              f"{h['relmse']:.5f} | {fmt(ratio, '.2f')} |")
    print("efficiency ratio = (Cycles relMSE x s) / (Helix relMSE x s): > 1 means Helix reaches a given error sooner")

    print()
    print(f"error split ({100 * rope.mean():.1f}% of the pixels are rope):")
    print("| spp | renderer | relMSE rope | relMSE floor | floor share | chroma share |")
    print("|---|---|---|---|---|---|")
    for spp in args.spp:
        for name in results:
            e = results[name][spp]
            print(f"| {spp} | {name} | {e['rope']:.5f} | {e['floor']:.5f} | {100 * e['floor_share']:.0f}% | "
                  f"{100 * e['chroma_share']:.0f}% |")

    print()
    times = {}
    for name in results:
        pts = [(results[name][s]["s"], results[name][s]["relmse"]) for s in args.spp]
        times[name], slope = fit_time_to(pts, args.target)
        print(f"{name}: log-log slope {fmt(slope, '.3f')}, time to relMSE {args.target:g}: {fmt(times[name], '.2f')} s")
    if have_cycles and times["Helix"] > 0:
        print(f"time-to-target ratio Cycles / Helix: {fmt(times['Cycles'] / times['Helix'], '.2f')}")

    if adaptive:
        base = 64 if 64 in args.spp else min(args.spp, key=lambda s: abs(math.log(s / 64)))
        goal, t_uniform = results["Helix"][base]["relmse"], results["Helix"][base]["s"]
        print()
        print(f"Helix adaptive (--noise-threshold {args.adaptive:g}, min spp min(16, cap)):")
        print("| cap spp | mean spp | s | relMSE | rope | floor |")
        print("|---|---|---|---|---|---|")
        for a in adaptive:
            print(f"| {a['cap']} | {a['mean_spp']:.1f} | {a['s']:.2f} | {a['relmse']:.5f} | {a['rope']:.5f} | {a['floor']:.5f} |")
        t_adaptive, _ = fit_time_to([(a["s"], a["relmse"]) for a in adaptive], goal)
        print(f"time to uniform {base} spp's relMSE {goal:.5f}: adaptive {fmt(t_adaptive, '.2f')} s, uniform "
              f"{t_uniform:.2f} s, ratio {fmt(t_adaptive / t_uniform, '.2f')} (goal <= 0.67)")

    print()
    means = {}
    for name, ref in refs.items():
        rgb = load_rgb(ref)
        means[name] = {"all": float(rgb.mean()), "rope": float(rgb[rope].mean()), "floor": float(rgb[~rope].mean())}
    for name, m in means.items():
        print(f"{name} reference mean: all {m['all']:.4f}  rope {m['rope']:.4f}  floor {m['floor']:.4f}")
    if have_cycles:
        print("mean brightness Helix / Cycles: " + "  ".join(
            f"{k} {means['Helix'][k] / means['Cycles'][k]:.3f}" for k in ("all", "rope", "floor")))
        write_preview([refs["Helix"], refs["Cycles"]], out / "references.png")
        print(f"references side by side (Helix | Cycles, sRGB): {out / 'references.png'}")
        # The two scenes are built separately: if they do not match, the ratios above
        # compare different images (a wrong frame once turned Cycles' rope by 90 degrees).
        off = {k: means["Helix"][k] / means["Cycles"][k] for k in ("rope", "floor")}
        if any(not 0.9 <= r <= 1.1 for r in off.values()):
            print("WARNING: the references differ by more than 10% in mean brightness: the two scenes do not "
                  "match and the efficiency ratios are not comparable; look at references.png")
    else:
        write_preview([refs["Helix"]], out / "references.png")

    (out / "results.json").write_text(json.dumps({
        "args": {k: v for k, v in vars(args).items()}, "keys": keys, "floor_z_mm": floor_z,
        "results": {n: {str(s): v for s, v in r.items()} for n, r in results.items()},
        "adaptive": adaptive, "time_to_target_s": times, "reference_means": means,
        "date": time.strftime("%Y-%m-%d %H:%M:%S")}, indent=1))
    print(f"results: {out / 'results.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
