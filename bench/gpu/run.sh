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

scenes=("$here"/scenes/*.txt)
if [ ! -e "${scenes[0]}" ]; then
  echo "run.sh: no scene files in bench/gpu/scenes; run: node packages/cli/bin/sdfgraph.js bench --export-gpu" >&2
  exit 1
fi
{
  command -v nvidia-smi > /dev/null && nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader | sed 's/^/nvidia-smi: /' || true
  "$bin" -n "$frames" -o "$here/results.md" "${scenes[@]}"
} 2>&1 | tee "$here/results.txt"
if command -v nvidia-smi > /dev/null; then
  gpu="$(nvidia-smi --query-gpu=name,driver_version --format=csv,noheader | head -n 1)"
  printf '\nnvidia-smi: %s\n' "$gpu" >> "$here/results.md"
fi
# Which scene files (and so which shaders) these numbers are for: compare with a fresh export.
printf 'Scene files: sha256 %s (of bench/gpu/scenes/*.txt in name order).\n' "$(cat "${scenes[@]}" | sha256sum | cut -c1-16)" >> "$here/results.md"
if [ -n "${OUT:-}" ]; then cp "$here/results.md" "$here/results.txt" "$OUT/"; fi
