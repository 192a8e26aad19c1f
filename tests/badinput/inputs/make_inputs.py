#!/usr/bin/env python3
"""Writes the two valid base models of the bad-input table (cases.txt edits copies of them):

  triangle.gltf  one indexed triangle, (0,0,0) (1,0,0) (0,1,0); its indices and its positions are
                 two separate buffers, each a base64 data: URI, so that a row can swap one of
                 them as text; one JSON object a line, so that each edit is unique text.
  triangle.glb   the same triangle as GLB: both buffers' bytes in the BIN chunk (buffer 0).
  textured.gltf  triangle.gltf with TEXCOORD_0 (a third buffer) and a material whose base colour
                 texture is a 2x2 RGB PNG, also a data: URI (so a row can break the PNG inside a
                 model that is otherwise valid).

Run from this folder: python3 make_inputs.py (the output is deterministic)."""
import base64, json, struct, zlib

indices = struct.pack('<3H', 0, 1, 2) + b'\0\0'           # 8 bytes, padded to 4
positions = struct.pack('<9f', 0, 0, 0, 1, 0, 0, 0, 1, 0)  # 36 bytes
def uri(b): return 'data:application/octet-stream;base64,' + base64.b64encode(b).decode()

def png(w, h):
    raw = b''.join(b'\0' + bytes((x * 80 + y * 40) % 256 for x in range(w) for _ in range(3))
                   for y in range(h))
    def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
    return (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0)) +
            chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))

def lines(accessors, views, buffers, extra=()):
    out = ['{',
           '"asset": {"version": "2.0", "generator": "gimbal-demo tests/badinput/inputs/make_inputs.py"},',
           '"scene": 0,',
           '"scenes": [{"nodes": [0]}],',
           '"nodes": [{"mesh": 0}],',
           '"meshes": [{"primitives": [{"attributes": {"POSITION": 1%s}, "indices": 0, "mode": 4%s}]}],'
           % ((', "TEXCOORD_0": 2', ', "material": 0') if extra else ('', ''))]
    out += list(extra)
    out += ['"accessors": [']
    out += [',\n'.join(json.dumps(a) for a in accessors), '],', '"bufferViews": [']
    out += [',\n'.join(json.dumps(v) for v in views), '],', '"buffers": [']
    out += [',\n'.join(json.dumps(b) for b in buffers), ']', '}']
    return '\n'.join(out) + '\n'

accessors = [
    {"bufferView": 0, "componentType": 5123, "count": 3, "type": "SCALAR"},
    {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
]
gltf = lines(accessors,
             [{"buffer": 0, "byteOffset": 0, "byteLength": 6, "target": 34963},
              {"buffer": 1, "byteOffset": 0, "byteLength": 36, "target": 34962}],
             [{"byteLength": 8, "uri": uri(indices)}, {"byteLength": 36, "uri": uri(positions)}])
open('triangle.gltf', 'w').write(gltf)

uvs = struct.pack('<6f', 0, 0, 1, 0, 0, 1)  # 24 bytes
textured = lines(accessors + [{"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2"}],
                 [{"buffer": 0, "byteOffset": 0, "byteLength": 6, "target": 34963},
                  {"buffer": 1, "byteOffset": 0, "byteLength": 36, "target": 34962},
                  {"buffer": 2, "byteOffset": 0, "byteLength": 24, "target": 34962}],
                 [{"byteLength": 8, "uri": uri(indices)}, {"byteLength": 36, "uri": uri(positions)},
                  {"byteLength": 24, "uri": uri(uvs)}],
                 extra=['"materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],',
                        '"textures": [{"source": 0}],',
                        '"images": [{"uri": "data:image/png;base64,%s"}],'
                        % base64.b64encode(png(2, 2)).decode()])
open('textured.gltf', 'w').write(textured)

js = lines(accessors,
           [{"buffer": 0, "byteOffset": 0, "byteLength": 6, "target": 34963},
            {"buffer": 0, "byteOffset": 8, "byteLength": 36, "target": 34962}],
           [{"byteLength": 44}]).encode()
js += b' ' * (-len(js) % 4)
binary = indices + positions
body = struct.pack('<I4s', len(js), b'JSON') + js + struct.pack('<I4s', len(binary), b'BIN\0') + binary
open('triangle.glb', 'wb').write(b'glTF' + struct.pack('<II', 2, 12 + len(body)) + body)
