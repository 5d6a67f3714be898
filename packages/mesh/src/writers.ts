import type { Mesh } from 'three';
import type { MeshData, MeshFormat } from './types.js';

// three.js loads only when a file is written: meshing itself needs none of it, and a command that
// fails on its flags, or a worker that is cancelled, never pays for it.

/** The mesh as a three.js object for the exporters. */
async function toObject(data: MeshData): Promise<Mesh> {
  const { BufferAttribute, BufferGeometry, Mesh, MeshStandardMaterial } = await import('three');
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(data.positions, 3));
  geometry.setAttribute('normal', new BufferAttribute(data.normals, 3));
  if (data.colors) geometry.setAttribute('color', new BufferAttribute(data.colors, 3));
  geometry.setIndex(new BufferAttribute(data.indices, 1));
  const mesh = new Mesh(geometry, new MeshStandardMaterial({ vertexColors: !!data.colors }));
  mesh.name = 'sdfgraph';
  return mesh;
}

/**
 * Writes a mesh with three.js's exporters: binary STL (geometry only), OBJ with the common
 * "v x y z r g b" vertex colours, binary little-endian PLY with float vertex colours, binary glTF
 * (COLOR_0). Colours are linear rgb in the mesh and written as each format expects them.
 */
export async function writeMesh(mesh: MeshData, format: MeshFormat): Promise<Uint8Array> {
  const object = await toObject(mesh);
  switch (format) {
    case 'stl': {
      const { STLExporter } = await import('three/examples/jsm/exporters/STLExporter.js');
      const view = new STLExporter().parse(object, { binary: true }) as DataView;
      return new Uint8Array(view.buffer, view.byteOffset, view.byteLength);
    }
    case 'obj': {
      const { OBJExporter } = await import('three/examples/jsm/exporters/OBJExporter.js');
      return new TextEncoder().encode(new OBJExporter().parse(object));
    }
    case 'ply': {
      const { PLYExporter } = await import('three/examples/jsm/exporters/PLYExporter.js');
      // parse returns the file too; a callback would go through requestAnimationFrame, which Node lacks.
      const result = new PLYExporter().parse(object, undefined as unknown as (res: ArrayBuffer) => void, {
        binary: true,
        littleEndian: true,
        excludeAttributes: mesh.colors ? [] : ['color'],
      });
      return new Uint8Array(result as ArrayBuffer);
    }
    case 'glb': {
      installFileReader();
      const [{ Scene }, { GLTFExporter }] = await Promise.all([
        import('three'),
        import('three/examples/jsm/exporters/GLTFExporter.js'),
      ]);
      const scene = new Scene();
      scene.add(object);
      const result = await new GLTFExporter().parseAsync(scene, { binary: true });
      return new Uint8Array(result as ArrayBuffer);
    }
  }
}

/**
 * GLTFExporter reads its Blobs with FileReader, which Node lacks (it has Blob): a minimal one
 * over Blob.arrayBuffer, only where there is none (browsers and workers keep theirs).
 */
function installFileReader(): void {
  const g = globalThis as { FileReader?: unknown };
  if (g.FileReader) return;
  g.FileReader = class {
    result: ArrayBuffer | string | null = null;
    onload: ((e: unknown) => void) | null = null;
    onloadend: ((e: unknown) => void) | null = null;
    readAsArrayBuffer(blob: Blob): void {
      void blob.arrayBuffer().then((buffer) => this.done(buffer));
    }
    readAsDataURL(blob: Blob): void {
      void blob
        .arrayBuffer()
        .then((buffer) =>
          this.done(`data:${blob.type || 'application/octet-stream'};base64,${Buffer.from(buffer).toString('base64')}`),
        );
    }
    private done(result: ArrayBuffer | string): void {
      this.result = result;
      this.onload?.({ target: this });
      this.onloadend?.({ target: this });
    }
  };
}
