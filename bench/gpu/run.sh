#!/usr/bin/env bash
# Builds and runs the native GPU benchmark (sdfbench.c) over the scene files in bench/gpu/scenes/
# (written by `node packages/cli/bin/sdfgraph.js bench --export-gpu`), in one go, on a machine with
# a GPU and no display. Writes bench/gpu/results.md (the table that bench/RESULTS.md includes) and
# bench/gpu/results.txt (the full log), and copies both to $OUT when that is set.
#
# EGL and GLES come from the system (libEGL.so.1, libGLESv2.so.2 through glvnd and the GPU's driver).
# Where they are missing, put their Debian packages in .gl/ at the repository root (see README.md):
# they are unpacked first.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
frames="${FRAMES:-30}"

if compgen -G "$root/.gl/*.deb" > /dev/null; then
  for f in "$root"/.gl/*.deb; do dpkg -x "$f" /; done
  ldconfig
fi
# NVIDIA's EGL vendor file where the driver is mounted outside the usual place.
nv=/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json
if [ -z "${__EGL_VENDOR_LIBRARY_FILENAMES:-}" ] && [ -f "$nv" ]; then export __EGL_VENDOR_LIBRARY_FILENAMES="$nv"; fi
# Measure real compiles, not the drivers' shader caches.
export __GL_SHADER_DISK_CACHE=0 MESA_SHADER_CACHE_DISABLE=true

cc=""
for c in cc gcc clang; do command -v "$c" > /dev/null && cc="$c" && break; done
bin="$here/sdfbench"
if [ -n "$cc" ]; then
  "$cc" -O2 -std=c11 -Wall -o "$bin" "$here/sdfbench.c" -ldl
elif [ ! -x "$bin" ]; then
  echo "run.sh: no C compiler and no prebuilt bench/gpu/sdfbench" >&2
  exit 1
fi

# Three sets: scenes/ (every preset and the scaling scenes, both modes; `sdfgraph bench --export-gpu`),
# reference/ (per preset its editor shader, shadertoy export and hand-written reference, written by
# the same export; ROUNDS rounds, default 3, best kept) and cull/ (the scaling scenes in each culling
# style, fast mode; `sdfgraph bench --cull-styles`), in the order SETS gives (default
# "scenes reference cull"; a set with no files is skipped). Each writes <set>.md-style results:
# scenes -> results.md / results.txt, reference -> reference.md / reference.txt, cull -> cull.md / cull.txt.
gpu_line() {
  if command -v nvidia-smi > /dev/null; then
    printf '\nnvidia-smi: %s\n' "$(nvidia-smi --query-gpu=name,driver_version --format=csv,noheader | head -n 1)"
  fi
}
for set in ${SETS:-scenes reference cull}; do
  files=("$here/$set"/*.txt)
  if [ ! -e "${files[0]}" ]; then
    [ "$set" = scenes ] && echo "run.sh: no scene files in bench/gpu/scenes; run: node packages/cli/bin/sdfgraph.js bench --export-gpu" >&2
    continue
  fi
  name=$([ "$set" = scenes ] && echo results || echo "$set")
  rounds=$([ "$set" = reference ] && echo "${ROUNDS:-3}" || echo 1)
  if ! {
    command -v nvidia-smi > /dev/null && nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader | sed 's/^/nvidia-smi: /' || true
    "$bin" -n "$frames" -r "$rounds" -o "$here/$name.md" "${files[@]}"
  } 2>&1 | tee "$here/$name.txt"; then
    echo "run.sh: sdfbench failed on the $set set (above: its message; no GPU or no EGL/GLES driver here?); bench/gpu/$name.md was not written" >&2
    exit 1
  fi
  gpu_line >> "$here/$name.md"
  # Which scene files (and so which shaders) these numbers are for: compare with a fresh export.
  printf 'Scene files: sha256 %s (of bench/gpu/%s/*.txt in name order).\n' "$(cat "${files[@]}" | sha256sum | cut -c1-16)" "$set" >> "$here/$name.md"
  if [ -n "${OUT:-}" ]; then cp "$here/$name.md" "$here/$name.txt" "$OUT/"; fi
done
