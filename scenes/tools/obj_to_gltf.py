#!/usr/bin/env python3
"""obj_to_gltf.py: a scene file (JSON) with its OBJ/MTL meshes as one glTF 2.0 file.

  scenes/tools/obj_to_gltf.py SCENE.json OUT.gltf|OUT.glb [--group T R S]

Writes the scene file's camera (a perspective camera of its fov and aspect ratio), its meshes
(a node per OBJ object, holding the object's vertices relative to its centre, with the mesh
file's transform), the MTL materials (Kd and map_Kd as the base colour, metallic 0 and
roughness 1, so diffuse; Ke as emissiveFactor times KHR_materials_emissive_strength; d as BLEND,
map_d as MASK with the base colour texture's alpha), its quad lights as emissive quads and its
sun as a KHR_lights_punctual directional light (irradiance times 683 lux). A .gltf keeps its
buffer as a .bin and its images as files beside it (copied); a .glb holds both.
--group T R S puts every node under one parent node of translation T (x,y,z), rotation R
(degrees about x, y, z) and uniform scale S, the vertices moved by its inverse, so the scene
is unchanged (exercises node hierarchies).
Uses the standard library only.
"""
import argparse
import json
import math
import os
import shutil
import struct
import sys


def read_mtl(path):
    mats, cur = {}, None
    for line in open(path):
        t = line.split('#')[0].split()
        if not t:
            continue
        if t[0] == 'newmtl':
            cur = mats.setdefault(t[1], {})
        elif cur is not None and t[0] in ('Kd', 'Ke'):
            cur[t[0]] = [float(x) for x in t[1:4]]
        elif cur is not None and t[0] == 'd':
            cur['d'] = float(t[1])
        elif cur is not None and t[0] in ('map_Kd', 'map_d'):
            cur[t[0]] = os.path.join(os.path.dirname(path), t[-1])
    return mats


def read_obj(path):
    """Objects as (name, [(material, [(v, vt, vn) x 3])])."""
    vs, vts, vns, mats = [], [], [], {}
    objects, name, mat = [], 'object', None
    def current():
        if not objects or objects[-1][0] != name:
            objects.append((name, {}))
        return objects[-1][1]
    for line in open(path):
        t = line.split('#')[0].split()
        if not t:
            continue
        if t[0] == 'v':
            vs.append([float(x) for x in t[1:4]])
        elif t[0] == 'vt':
            vts.append([float(x) for x in t[1:3]])
        elif t[0] == 'vn':
            vns.append([float(x) for x in t[1:4]])
        elif t[0] in ('o', 'g'):
            name = t[1] if len(t) > 1 else 'object'
        elif t[0] == 'usemtl':
            mat = t[1]
        elif t[0] == 'mtllib':
            mats.update(read_mtl(os.path.join(os.path.dirname(path), t[1])))
        elif t[0] == 'f':
            corners = []
            for c in t[1:]:
                parts = (c.split('/') + ['', ''])[:3]
                idx = []
                for p, n in zip(parts, (len(vs), len(vts), len(vns))):
                    idx.append(None if p == '' else (int(p) - 1 if int(p) > 0 else n + int(p)))
                corners.append((vs[idx[0]], vts[idx[1]] if idx[1] is not None else None,
                                vns[idx[2]] if idx[2] is not None else None))
            tris = current().setdefault(mat, [])
            for i in range(2, len(corners)):
                tris.append((corners[0], corners[i - 1], corners[i]))
    return objects, mats


def rot_matrix(deg):
    """Rotation about x, then y, then z (the scene file's order), as a 3x3 row-major matrix."""
    rx, ry, rz = (math.radians(d) for d in deg)
    X = [[1, 0, 0], [0, math.cos(rx), -math.sin(rx)], [0, math.sin(rx), math.cos(rx)]]
    Y = [[math.cos(ry), 0, math.sin(ry)], [0, 1, 0], [-math.sin(ry), 0, math.cos(ry)]]
    Z = [[math.cos(rz), -math.sin(rz), 0], [math.sin(rz), math.cos(rz), 0], [0, 0, 1]]
    mul = lambda A, B: [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    return mul(Z, mul(Y, X))


def quat(m):
    """Unit quaternion (x, y, z, w) of a rotation matrix."""
    tr = m[0][0] + m[1][1] + m[2][2]
    if tr > 0:
        s = math.sqrt(tr + 1) * 2
        return [(m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, s / 4]
    i = max(range(3), key=lambda k: m[k][k])
    j, k = (i + 1) % 3, (i + 2) % 3
    s = math.sqrt(1 + m[i][i] - m[j][j] - m[k][k]) * 2
    q = [0, 0, 0, (m[k][j] - m[j][k]) / s]
    q[i] = s / 4
    q[j] = (m[j][i] + m[i][j]) / s
    q[k] = (m[k][i] + m[i][k]) / s
    return q


class Writer:
    def __init__(self):
        self.bin = bytearray()
        self.g = {'asset': {'version': '2.0', 'generator': 'icrender scenes/tools/obj_to_gltf.py'},
                  'scene': 0, 'scenes': [{'nodes': []}], 'nodes': [], 'meshes': [], 'materials': [],
                  'accessors': [], 'bufferViews': []}

    def view(self, data, target=None):
        while len(self.bin) % 4:
            self.bin.append(0)
        v = {'buffer': 0, 'byteOffset': len(self.bin), 'byteLength': len(data)}
        if target:
            v['target'] = target
        self.bin += data
        self.g['bufferViews'].append(v)
        return len(self.g['bufferViews']) - 1

    def accessor(self, values, kind, ctype=5126):
        n = {'SCALAR': 1, 'VEC2': 2, 'VEC3': 3}[kind]
        fmt = {5126: 'f', 5125: 'I'}[ctype]
        flat = [x for v in values for x in (v if n > 1 else [v])]
        view = self.view(struct.pack('<%d%s' % (len(flat), fmt), *flat), 34963 if ctype == 5125 else 34962)
        a = {'bufferView': view, 'componentType': ctype, 'count': len(values), 'type': kind}
        if kind == 'VEC3':
            a['min'] = [min(v[i] for v in values) for i in range(3)]
            a['max'] = [max(v[i] for v in values) for i in range(3)]
        self.g['accessors'].append(a)
        return len(self.g['accessors']) - 1


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('scene')
    ap.add_argument('out')
    ap.add_argument('--group', nargs=3, metavar=('T', 'R', 'S'), help='x,y,z  x,y,z  s')
    args = ap.parse_args()
    scene = json.load(open(args.scene))
    base = os.path.dirname(os.path.abspath(args.scene))
    out_dir = os.path.dirname(os.path.abspath(args.out))
    glb = args.out.lower().endswith('.glb')
    w = Writer()
    g = w.g
    root_nodes = g['scenes'][0]['nodes']
    group_inv = None
    if args.group:
        t = [float(x) for x in args.group[0].split(',')]
        r = [float(x) for x in args.group[1].split(',')]
        s = float(args.group[2])
        R = rot_matrix(r)
        g['nodes'].append({'name': 'group', 'translation': t, 'rotation': quat(R), 'scale': [s, s, s], 'children': []})
        root_nodes.append(0)
        # p_local = R^T (p - t) / s
        group_inv = lambda p: [sum(R[k][i] * (p[k] - t[k]) for k in range(3)) / s for i in range(3)]
        parent = g['nodes'][0]['children']
    else:
        parent = root_nodes
    images, textures, materials = {}, {}, {}

    def texture(path):
        if path in textures:
            return textures[path]
        if glb:
            data = open(path, 'rb').read()
            mime = 'image/png' if data[:4] == b'\x89PNG' else 'image/jpeg'
            g.setdefault('images', []).append({'bufferView': w.view(data), 'mimeType': mime})
        else:
            name = os.path.basename(path)
            if os.path.abspath(path) != os.path.join(out_dir, name):
                shutil.copyfile(path, os.path.join(out_dir, name))
            g.setdefault('images', []).append({'uri': name})
        g.setdefault('textures', []).append({'source': len(g['images']) - 1})
        textures[path] = len(g['textures']) - 1
        return textures[path]

    def material(name, m):
        if name in materials:
            return materials[name]
        kd = m.get('Kd', [0.5, 0.5, 0.5])
        pbr = {'baseColorFactor': kd + [m.get('d', 1.0)], 'metallicFactor': 0.0, 'roughnessFactor': 1.0}
        mat = {'name': name, 'pbrMetallicRoughness': pbr}
        if 'map_Kd' in m:
            pbr['baseColorFactor'] = [1, 1, 1, m.get('d', 1.0)]
            pbr['baseColorTexture'] = {'index': texture(m['map_Kd'])}
        if 'map_d' in m:
            mat['alphaMode'] = 'MASK'
        elif m.get('d', 1.0) < 1:
            mat['alphaMode'] = 'BLEND'
        ke = m.get('Ke', [0, 0, 0])
        if max(ke) > 0:
            strength = max(ke)
            mat['emissiveFactor'] = [k / strength for k in ke]
            if strength != 1:
                mat['extensions'] = {'KHR_materials_emissive_strength': {'emissiveStrength': strength}}
                g.setdefault('extensionsUsed', []).append('KHR_materials_emissive_strength')
        g['materials'].append(mat)
        materials[name] = len(g['materials']) - 1
        return materials[name]

    def add_node(name, prims):
        """prims: [(material index, [(p, uv, n) x 3])], world positions."""
        pts = [c[0] for _, tris in prims for tri in tris for c in tri]
        if group_inv:
            pts = [group_inv(p) for p in pts]
        centre = [(min(p[i] for p in pts) + max(p[i] for p in pts)) / 2 for i in range(3)]
        primitives = []
        for mat, tris in prims:
            keys, pos, uvs, nrm, idx = {}, [], [], [], []
            has_uv = all(c[1] is not None for tri in tris for c in tri)
            has_n = all(c[2] is not None for tri in tris for c in tri)
            for tri in tris:
                for c in tri:
                    key = (tuple(c[0]), tuple(c[1] or ()), tuple(c[2] or ()))
                    if key not in keys:
                        keys[key] = len(pos)
                        p = group_inv(c[0]) if group_inv else c[0]
                        pos.append([p[i] - centre[i] for i in range(3)])
                        if has_uv:
                            uvs.append([c[1][0], 1 - c[1][1]])
                        if has_n:
                            n = c[2]
                            if group_inv:  # rotation only: the scale is uniform
                                n = [sum(R[k][i] * n[k] for k in range(3)) for i in range(3)]
                            nrm.append(n)
                    idx.append(keys[key])
            attrs = {'POSITION': w.accessor(pos, 'VEC3')}
            if has_n:
                attrs['NORMAL'] = w.accessor(nrm, 'VEC3')
            if has_uv:
                attrs['TEXCOORD_0'] = w.accessor(uvs, 'VEC2')
            primitives.append({'attributes': attrs, 'indices': w.accessor(idx, 'SCALAR', 5125), 'material': mat})
        g['meshes'].append({'name': name, 'primitives': primitives})
        g['nodes'].append({'name': name, 'mesh': len(g['meshes']) - 1, 'translation': centre})
        parent.append(len(g['nodes']) - 1)

    if group_inv:
        R = rot_matrix([float(x) for x in args.group[1].split(',')])
    for mesh in scene['meshes']:
        if 'transform' in mesh:
            sys.exit('obj_to_gltf: mesh transforms are not supported')
        objects, mats = read_obj(os.path.join(base, mesh['file']))
        for name, by_mat in objects:
            prims = [(material(m or 'default', mats.get(m, {})), [[(c[0], c[1], c[2]) for c in tri] for tri in tris])
                     for m, tris in by_mat.items()]
            add_node(name, prims)
    for i, q in enumerate(scene.get('quad_lights', [])):
        c, u, v = q['corner'], q['edge_u'], q['edge_v']
        p = [c, [c[k] + u[k] for k in range(3)], [c[k] + u[k] + v[k] for k in range(3)], [c[k] + v[k] for k in range(3)]]
        m = material('quad_light_%d' % i, {'Kd': [0, 0, 0], 'Ke': q['radiance']})
        add_node('quad_light_%d' % i, [(m, [[(p[0], None, None), (p[1], None, None), (p[2], None, None)],
                                            [(p[0], None, None), (p[2], None, None), (p[3], None, None)]])])
    sun = scene.get('sun')
    if sun:
        d = sun['direction']
        n = math.sqrt(sum(x * x for x in d))
        d = [x / n for x in d]
        radius = math.radians(sun.get('angular_radius_deg', 0.27))
        if abs(radius - math.radians(0.27)) > 1e-9:
            sys.exit('obj_to_gltf: a sun of another angular radius than 0.27 degrees cannot be carried over')
        e = [r * 2 * math.pi * (1 - math.cos(radius)) for r in sun['radiance']]  # irradiance, W/m^2
        peak = max(e)
        g.setdefault('extensions', {})['KHR_lights_punctual'] = {
            'lights': [{'name': 'sun', 'type': 'directional', 'color': [x / peak for x in e], 'intensity': peak * 683}]}
        g.setdefault('extensionsUsed', []).append('KHR_lights_punctual')
        # The light shines along the node's -z: turn -z onto -d.
        fwd = [-x for x in d]
        up = [0, 1, 0] if abs(fwd[1]) < 0.99 else [1, 0, 0]
        right = [fwd[1] * up[2] - fwd[2] * up[1], fwd[2] * up[0] - fwd[0] * up[2], fwd[0] * up[1] - fwd[1] * up[0]]
        rn = math.sqrt(sum(x * x for x in right))
        right = [x / rn for x in right]
        up = [right[1] * fwd[2] - right[2] * fwd[1], right[2] * fwd[0] - right[0] * fwd[2], right[0] * fwd[1] - right[1] * fwd[0]]
        g['nodes'].append({'name': 'sun', 'rotation': quat([[right[i], up[i], -fwd[i]] for i in range(3)]),
                           'extensions': {'KHR_lights_punctual': {'light': 0}}})
        root_nodes.append(len(g['nodes']) - 1)
    cam = scene['camera']
    eye, at, up = cam['eye'], cam['look_at'], cam.get('up', [0, 1, 0])
    fwd = [at[i] - eye[i] for i in range(3)]
    fn = math.sqrt(sum(x * x for x in fwd))
    fwd = [x / fn for x in fwd]
    right = [fwd[1] * up[2] - fwd[2] * up[1], fwd[2] * up[0] - fwd[0] * up[2], fwd[0] * up[1] - fwd[1] * up[0]]
    rn = math.sqrt(sum(x * x for x in right))
    right = [x / rn for x in right]
    up = [right[1] * fwd[2] - right[2] * fwd[1], right[2] * fwd[0] - right[0] * fwd[2], right[0] * fwd[1] - right[1] * fwd[0]]
    width, height = cam.get('width', 600), cam.get('height', 400)
    g['cameras'] = [{'name': 'camera', 'type': 'perspective',
                     'perspective': {'yfov': math.radians(cam.get('fov', 45)), 'aspectRatio': width / height, 'znear': 0.01}}]
    g['nodes'].append({'name': 'camera', 'camera': 0, 'translation': eye,
                       'rotation': quat([[right[i], up[i], -fwd[i]] for i in range(3)])})
    root_nodes.append(len(g['nodes']) - 1)
    while len(w.bin) % 4:
        w.bin.append(0)
    g['buffers'] = [{'byteLength': len(w.bin)}]
    if glb:
        js = json.dumps(g, separators=(',', ':')).encode()
        js += b' ' * (-len(js) % 4)
        body = struct.pack('<II', len(js), 0x4E4F534A) + js + struct.pack('<II', len(w.bin), 0x004E4942) + bytes(w.bin)
        open(args.out, 'wb').write(struct.pack('<III', 0x46546C67, 2, 12 + len(body)) + body)
    else:
        bin_name = os.path.splitext(os.path.basename(args.out))[0] + '.bin'
        g['buffers'][0]['uri'] = bin_name
        open(os.path.join(out_dir, bin_name), 'wb').write(bytes(w.bin))
        json.dump(g, open(args.out, 'w'), indent=1)


if __name__ == '__main__':
    main()
