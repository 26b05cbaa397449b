"""Blender 3.4 script of the side-by-side benchmark: build the Cycles half of the scene
that side_by_side.py describes, render it on the CPU and write a 32-bit EXR.

    blender -b --factory-startup --python cycles_scene.py -- SCENE.json OUT.exr \
        --spp N [--seed S] [--threads T]

SCENE.json is written by side_by_side.py (units: metres): the wires exactly as
`helix export` computes them (world polylines, radius, material name), the principled
materials, camera (horizontal fov), one rectangular area light (power in W), the floor
and the uniform world. Every conversion from Helix's units happens in side_by_side.py;
this script only maps the JSON one to one onto Blender data.

Settings that make the comparison fair (the issue 9 method): wires as Cycles hair curves
with shape THICK (Embree round curves, Helix draws round wires as curves too), CPU, fixed
thread count, no adaptive sampling, no denoising, no clamping, every bounce limit at the
scene's max bounces, Blackman-Harris pixel filter, Standard view transform, 32-bit EXR.

The last stdout line starting with HELIX_BENCH is a JSON summary: build_s (Python scene
construction) and render_s (the render call alone: Cycles' sync, BVH build and sampling;
not the scene construction and not the EXR write).
"""
import argparse
import json
import math
import sys
import time

import bpy
import numpy as np
from mathutils import Matrix, Vector


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="cycles_scene.py")
    p.add_argument("scene")
    p.add_argument("output")
    p.add_argument("--spp", type=int, required=True)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--threads", type=int, default=2)
    return p.parse_args(argv)


def look_at_matrix(eye, target, up):
    """World matrix of a Blender camera / area light at eye facing target: local -Z
    points at the target, local +Y is up (made orthogonal)."""
    eye, target, up = Vector(eye), Vector(target), Vector(up)
    back = (eye - target).normalized()          # local +Z
    right = up.cross(back).normalized()         # local +X
    true_up = back.cross(right)                 # local +Y
    m = Matrix.Identity(4)
    for row in range(3):
        m[row][0], m[row][1], m[row][2], m[row][3] = right[row], true_up[row], back[row], eye[row]
    return m


def principled(name, m):
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    bsdf = mat.node_tree.nodes["Principled BSDF"]
    bsdf.distribution = "GGX"  # single-scattering GGX, as Helix's conductor
    bsdf.inputs["Base Color"].default_value = (*m["base_color"], 1.0)
    bsdf.inputs["Metallic"].default_value = m["metallic"]
    bsdf.inputs["Roughness"].default_value = m["roughness"]  # Cycles: GGX alpha = roughness^2
    bsdf.inputs["Specular"].default_value = m.get("specular", 0.5)
    return mat


def lambertian(name, albedo):
    """A pure Lambertian surface (Helix's default backdrop), not a principled one: the
    principled BSDF adds a specular layer that Helix's floor does not have."""
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    nodes.remove(nodes["Principled BSDF"])
    diffuse = nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Color"].default_value = (*albedo, 1.0)
    diffuse.inputs["Roughness"].default_value = 0.0  # Lambert, not Oren-Nayar
    links.new(diffuse.outputs["BSDF"], nodes["Material Output"].inputs["Surface"])
    return mat


def add_wires(scn, wires, materials):
    """One hair-curves object per material; each wire a poly curve with its radius."""
    by_material = {}
    for w in wires:
        by_material.setdefault(w["material"], []).append(w)
    for name, group in by_material.items():
        cu = bpy.data.curves.new("wires_" + name, "CURVE")
        cu.dimensions = "3D"
        radii = []
        for w in group:
            pts = np.asarray(w["points"], np.float32)
            sp = cu.splines.new("POLY")
            sp.points.add(len(pts) - 1)
            co = np.ones((len(pts), 4), np.float32)
            co[:, :3] = pts
            sp.points.foreach_set("co", co.ravel())
            r = np.full(len(pts), w["radius"], np.float32)
            sp.points.foreach_set("radius", r)
            radii.append(r)
        ob = bpy.data.objects.new("wires_" + name, cu)
        scn.collection.objects.link(ob)
        for o in scn.objects:
            o.select_set(False)
        bpy.context.view_layer.objects.active = ob
        ob.select_set(True)
        bpy.ops.object.convert(target="CURVES")  # legacy curve -> hair curves (Cycles curves)
        hair = bpy.context.view_layer.objects.active
        # The conversion keeps the point radii; set them again so that the radius is
        # exactly the exported one whatever the conversion does.
        radius = hair.data.attributes.get("radius")
        if radius is None:
            radius = hair.data.attributes.new("radius", "FLOAT", "POINT")
        radius.data.foreach_set("value", np.concatenate(radii))
        hair.data.materials.append(materials[name])


def main():
    args = parse_args()
    with open(args.scene) as f:
        S = json.load(f)
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o, do_unlink=True)
    scn = bpy.context.scene

    t0 = time.perf_counter()
    materials = {k: principled(k, v) for k, v in S["materials"].items()}
    add_wires(scn, S["wires"], materials)

    fl = S["floor"]
    bpy.ops.mesh.primitive_plane_add(size=2 * fl["half_size"], location=(0, 0, fl["z"]))
    bpy.context.active_object.data.materials.append(lambertian("floor", fl["albedo"]))

    L = S["light"]
    ld = bpy.data.lights.new("light", "AREA")
    ld.shape = "RECTANGLE"
    ld.size, ld.size_y = L["size"]
    ld.energy = L["power_w"]       # Cycles: radiance = power / (4 area), see side_by_side.py
    ld.spread = math.pi            # Lambertian
    lo = bpy.data.objects.new("light", ld)
    scn.collection.objects.link(lo)
    lo.matrix_world = look_at_matrix(L["center"], L["target"], L["up"])
    lo.visible_camera = False

    world = bpy.data.worlds.new("world")
    scn.world = world
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (*S["world"], 1.0)
    world.node_tree.nodes["Background"].inputs["Strength"].default_value = 1.0

    c = S["camera"]
    cd = bpy.data.cameras.new("camera")
    cd.sensor_fit = "HORIZONTAL"
    cd.angle = math.radians(c["fov_h_deg"])
    cd.clip_start, cd.clip_end = 1e-3, 1e3  # the rope is ~0.1 m away: default 0.1 m would clip it
    co = bpy.data.objects.new("camera", cd)
    scn.collection.objects.link(co)
    scn.camera = co
    co.matrix_world = look_at_matrix(c["eye"], c["target"], c["up"])
    build_s = time.perf_counter() - t0

    R = S["render"]
    scn.render.engine = "CYCLES"
    cy = scn.cycles
    cy.device = "CPU"
    cy.samples = args.spp
    cy.seed = args.seed
    cy.use_adaptive_sampling = False
    cy.use_denoising = False
    cy.sample_clamp_direct = 0.0
    cy.sample_clamp_indirect = 0.0
    cy.max_bounces = R["max_bounces"]
    for k in ("diffuse_bounces", "glossy_bounces", "transmission_bounces", "transparent_max_bounces"):
        setattr(cy, k, R["max_bounces"])
    cy.pixel_filter_type = "BLACKMAN_HARRIS"
    cy.filter_width = R["filter_width_px"]
    scn.cycles_curves.shape = "THICK"
    scn.render.threads_mode = "FIXED"
    scn.render.threads = args.threads
    scn.render.resolution_x, scn.render.resolution_y = R["width"], R["height"]
    scn.render.resolution_percentage = 100
    scn.render.film_transparent = False
    scn.render.use_persistent_data = False
    scn.view_settings.view_transform = "Standard"
    scn.view_settings.look = "None"
    settings = scn.render.image_settings
    settings.file_format = "OPEN_EXR"
    settings.color_depth = "32"
    settings.exr_codec = "ZIP"

    t0 = time.perf_counter()
    bpy.ops.render.render(write_still=False)
    render_s = time.perf_counter() - t0
    bpy.data.images["Render Result"].save_render(args.output, scene=scn)
    print("HELIX_BENCH " + json.dumps({"build_s": round(build_s, 4), "render_s": round(render_s, 4),
                                       "spp": args.spp, "threads": args.threads, "output": args.output}))
    sys.stdout.flush()


if __name__ == "__main__":
    main()
