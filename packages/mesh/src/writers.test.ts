import { describe, expect, it } from 'vitest';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import type { Mesh } from 'three';
import { meshDocument } from './meshDocument.js';
import { preset } from './testing/scenes.js';
import { writeMesh } from './writers.js';

const { mesh, stats } = await meshDocument(preset('csg-showcase'), { resolution: 32 });

describe('writeMesh', () => {
  it("GLB: three's GLTFLoader reads the same triangles, vertices and vertex colours", async () => {
    const bytes = await writeMesh(mesh, 'glb');
    expect(new TextDecoder().decode(bytes.subarray(0, 4))).toBe('glTF');
    const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
    const gltf = await new GLTFLoader().parseAsync(buffer, '');
    const loaded = gltf.scene.getObjectByName('sdfgraph') as Mesh;
    expect(loaded.geometry.index!.count / 3).toBe(stats.triangles);
    expect(loaded.geometry.getAttribute('position').count).toBe(stats.vertices);
    const color = loaded.geometry.getAttribute('color');
    expect(color.count).toBe(stats.vertices);
    expect(color.getX(7)).toBeCloseTo(mesh.colors![21], 5);
  });

  it('STL: binary, 84 + 50 bytes a triangle, and STLLoader reads the same triangle count', async () => {
    const bytes = await writeMesh(mesh, 'stl');
    expect(bytes.byteLength).toBe(84 + 50 * stats.triangles);
    const geometry = new STLLoader().parse(
      bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer,
    );
    expect(geometry.getAttribute('position').count / 3).toBe(stats.triangles);
  });

  it('OBJ: a "v x y z r g b" line a vertex and an "f" line a triangle', async () => {
    const text = new TextDecoder().decode(await writeMesh(mesh, 'obj'));
    const lines = text.split('\n');
    const vertices = lines.filter((l) => l.startsWith('v '));
    expect(vertices.length).toBe(stats.vertices);
    expect(vertices[0].trim().split(/\s+/).length).toBe(7);
    expect(lines.filter((l) => l.startsWith('f ')).length).toBe(stats.triangles);
  });

  it('PLY: binary little-endian with the vertex and face counts and float colour properties', async () => {
    const bytes = await writeMesh(mesh, 'ply');
    const header = new TextDecoder().decode(bytes.subarray(0, 400)).split('end_header')[0];
    expect(header).toContain('format binary_little_endian 1.0');
    expect(header).toContain(`element vertex ${stats.vertices}`);
    expect(header).toContain(`element face ${stats.triangles}`);
    // three's exporter writes float colours (sRGB, 0..1) for a float attribute; Blender and MeshLab read them.
    expect(header).toContain('property float red');
  });
});
