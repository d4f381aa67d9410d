#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Renders a LIGGGHTS/LAMMPS drum dump as camera footage, independently of the project's C++.

usage: render_drum_dump.py DUMP OUT.mp4 [options]

A second renderer beside the twin's camera (libanalysis/drum/DrumCamera) and render_lab_footage,
written apart from both: Python with NumPy, every pixel's coverage by supersampling (no OpenCV
drawing), painter's order by depth, optionally a pinhole camera in front of the drum instead of
an orthographic one. What a lab camera varies is an option, so one dump can be filmed in many
ways and the analysis' features compared across them (data/drum/README.md):

  lighting     --light uniform | gradient | vignette, --light-strength F, --light-direction DEG
  grey levels  --empty-level, --powder-level, --wall-level, --rim-level, --mount-level, --outside-level
  shading      --shading flat | lambert | glossy (spheres lit from --sun-direction)
  blur         --blur SIGMA_PX (Gaussian, after drawing)
  noise        --noise SIGMA (gray levels, seeded by --seed and the frame index)
  rim          --rim-px W (a dark ring outside the drum's inner circle), --mount-px W outside it
  camera       --camera-distance D (m from the drum's front plate; 0: orthographic)

Geometry (the dump's frame, as the project's drum decks write it): drum axis along y from y = 0
(front plate, towards the camera) to y = --length, centre line x = z = 0, gravity -z. The
camera looks along +y: image x = cx + s x, image y = cy - s z. With a pinhole at distance D in
front of the front plate, s = f / (D + y) with f chosen so that the front plate's inner circle
is --radius-px; the back plate's inner circle is then smaller, and the shell's inside shows
between the two (drawn at --wall-level).

Writes gray H.264 through the ffmpeg program (--crf, default 23; index at the front), or PNG frames when
OUT is a folder. Needs python3-numpy, python3-opencv (only its Gaussian blur) and ffmpeg.
"""
import argparse
import math
import os
import subprocess
import sys

import numpy as np


def read_dump(path):
    """Yields (timestep, dict column -> float array) for each snapshot of a custom text dump."""
    with open(path, "r", encoding="ascii", errors="replace") as f:
        lineno = 0
        step = None
        while True:
            line = f.readline()
            lineno += 1
            if not line:
                return
            if line.startswith("ITEM: TIMESTEP"):
                step = int(f.readline().split()[0])
                lineno += 1
            elif line.startswith("ITEM: NUMBER OF ATOMS"):
                count = int(f.readline().split()[0])
                lineno += 1
            elif line.startswith("ITEM: ATOMS"):
                names = line.split()[2:]
                rows = []
                for _ in range(count):
                    row = f.readline()
                    lineno += 1
                    if not row:
                        raise SystemExit(f"{path}:{lineno}: dump ends inside a snapshot")
                    rows.append(row.split())
                a = np.array(rows, dtype=float).reshape(count, len(names))
                cols = {n: a[:, k] for k, n in enumerate(names)}
                for need in ("x", "y", "z", "radius"):
                    if need not in cols:
                        raise SystemExit(f"{path}:{lineno}: the dump has no column '{need}' (has {' '.join(names)})")
                yield step, cols


class Camera:
    def __init__(self, o):
        self.o = o
        self.w, self.h = o.width, o.height
        self.cx, self.cy = o.cx, o.cy
        self.rpx = o.radius_px
        self.R = o.radius
        self.L = o.length
        self.D = o.camera_distance
        self.f = self.rpx * self.D / self.R if self.D > 0 else None

    def scale(self, y):
        """Pixels per metre at depth y (m from the front plate)."""
        if self.f is None:
            return np.full_like(np.asarray(y, dtype=float), self.rpx / self.R)
        return self.f / (self.D + np.asarray(y, dtype=float))

    def back_radius_px(self):
        return float(self.scale(self.L)) * self.R


def background(cam, o, ss):
    """Supersampled background: back light inside, shell (perspective), rim, mount, outside."""
    H, W = cam.h * ss, cam.w * ss
    # sub-sample centres in image pixel coordinates (pixel centres at integers)
    ys = (np.arange(H) + 0.5) / ss - 0.5
    xs = (np.arange(W) + 0.5) / ss - 0.5
    X, Y = np.meshgrid(xs, ys)
    dx, dy = X - cam.cx, Y - cam.cy
    rho = np.hypot(dx, dy)
    img = np.full((H, W), o.outside_level, dtype=np.float32)
    rim_out = cam.rpx + o.rim_px
    img[rho <= rim_out + o.mount_px] = o.mount_level
    img[rho <= rim_out] = o.rim_level
    back = cam.back_radius_px()
    img[rho <= cam.rpx] = o.wall_level
    img[rho <= back] = o.empty_level
    return img, dx, dy, rho


def light_field(cam, o, dx, dy):
    """Multiplicative light over the image (1 at the drum centre)."""
    u, v = dx / cam.rpx, dy / cam.rpx
    if o.light == "uniform" or o.light_strength == 0:
        return None
    if o.light == "gradient":
        th = math.radians(o.light_direction)
        return (1.0 + 0.5 * o.light_strength * (u * math.cos(th) + v * math.sin(th))).astype(np.float32)
    if o.light == "vignette":
        return (1.0 - o.light_strength * (u * u + v * v)).astype(np.float32)
    raise SystemExit(f"unknown --light {o.light}")


def draw_particles(img, cam, o, ss, cols):
    x, y, z, r = cols["x"], cols["y"], cols["z"], cols["radius"]
    order = np.argsort(-y)  # far (large y) first, the nearest last
    sun = np.array([math.cos(math.radians(o.sun_direction)), math.sin(math.radians(o.sun_direction)), 1.2])
    sun /= np.linalg.norm(sun)
    half = sun + np.array([0.0, 0.0, 1.0])
    half /= np.linalg.norm(half)
    H, W = img.shape
    front = cam.rpx * ss
    ccx, ccy = (cam.cx + 0.5) * ss, (cam.cy + 0.5) * ss  # centre in sub-sample index units (+0.5 offset)
    for i in order:
        s = float(cam.scale(y[i]))
        # centre in sub-sample coordinates: index k has centre (k + 0.5)/ss - 0.5 in pixels
        px = (cam.cx + x[i] * s + 0.5) * ss - 0.5
        py = (cam.cy - z[i] * s + 0.5) * ss - 0.5
        pr = r[i] * s * ss
        x0, x1 = max(0, int(math.floor(px - pr))), min(W - 1, int(math.ceil(px + pr)))
        y0, y1 = max(0, int(math.floor(py - pr))), min(H - 1, int(math.ceil(py + pr)))
        if x1 < x0 or y1 < y0:
            continue
        gx = np.arange(x0, x1 + 1, dtype=np.float32)
        gy = np.arange(y0, y1 + 1, dtype=np.float32)[:, None]
        u = (gx - px) / pr
        v = (gy - py) / pr
        q = u * u + v * v
        inside = q < 1.0
        # clipped to the front plate's inner circle
        inside &= (gx + 0.5 - ccx) ** 2 + (gy + 0.5 - ccy) ** 2 <= front * front
        if not inside.any():
            continue
        if o.shading == "flat":
            level = o.powder_level
        else:
            nz = np.sqrt(np.clip(1.0 - q, 0.0, 1.0))
            # normal in (image x, image -y, towards the camera): light from the upper left when
            # sun_direction is 135 deg
            diffuse = np.clip(u * sun[0] - v * sun[1] + nz * sun[2], 0.0, None)
            level = o.powder_level * (0.45 + 0.75 * diffuse)
            if o.shading == "glossy":
                spec = np.clip(u * half[0] - v * half[1] + nz * half[2], 0.0, None) ** 30
                level = level + o.highlight * spec
        patch = img[y0:y1 + 1, x0:x1 + 1]
        if np.isscalar(level):
            patch[inside] = level
        else:
            patch[inside] = level[inside]


def render(cols, cam, o, index, base):
    ss = o.supersample
    img, dx, dy, rho = base
    img = img.copy()
    draw_particles(img, cam, o, ss, cols)  # clipped to the front plate's inner circle
    light = light_field(cam, o, dx, dy)
    if light is not None:
        img *= light
    # coverage: the mean of each pixel's ss x ss sub-samples
    img = img.reshape(cam.h, ss, cam.w, ss).mean(axis=(1, 3))
    if o.blur > 0:
        import cv2
        img = cv2.GaussianBlur(img, (0, 0), o.blur)
    if o.noise > 0:
        rng = np.random.default_rng([o.seed, index])
        img = img + rng.normal(0.0, o.noise, img.shape).astype(np.float32)
    return np.clip(np.rint(img), 0, 255).astype(np.uint8)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dump")
    p.add_argument("out", help=".mp4 (H.264) or a folder for PNG frames")
    p.add_argument("--width", type=int, default=420)
    p.add_argument("--height", type=int, default=400)
    p.add_argument("--cx", type=float, default=207.0, help="drum centre, px (origin at the top-left pixel's centre)")
    p.add_argument("--cy", type=float, default=196.0)
    p.add_argument("--radius-px", type=float, default=170.0, help="inner radius at the front plate, px")
    p.add_argument("--radius", type=float, default=0.027, help="inner radius, m")
    p.add_argument("--length", type=float, default=0.012, help="axial length, m")
    p.add_argument("--camera-distance", type=float, default=0.0, help="pinhole to front plate, m (0: orthographic)")
    p.add_argument("--rim-px", type=float, default=4.0)
    p.add_argument("--mount-px", type=float, default=0.0)
    p.add_argument("--empty-level", type=float, default=200.0)
    p.add_argument("--powder-level", type=float, default=70.0)
    p.add_argument("--wall-level", type=float, default=120.0)
    p.add_argument("--rim-level", type=float, default=25.0)
    p.add_argument("--mount-level", type=float, default=150.0)
    p.add_argument("--outside-level", type=float, default=60.0)
    p.add_argument("--light", default="uniform", choices=["uniform", "gradient", "vignette"])
    p.add_argument("--light-strength", type=float, default=0.0)
    p.add_argument("--light-direction", type=float, default=30.0, help="deg, image axes, light increasing that way")
    p.add_argument("--shading", default="flat", choices=["flat", "lambert", "glossy"])
    p.add_argument("--sun-direction", type=float, default=135.0, help="deg in the image plane, y up")
    p.add_argument("--highlight", type=float, default=90.0, help="glossy: highlight gray levels")
    p.add_argument("--blur", type=float, default=0.0, help="Gaussian sigma, px")
    p.add_argument("--noise", type=float, default=0.0, help="sensor noise sigma, gray levels")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--supersample", type=int, default=4)
    p.add_argument("--fps", type=float, default=25.0)
    p.add_argument("--crf", type=float, default=23.0, help="H.264 quality (libx264's constant rate factor)")
    p.add_argument("--max-frames", type=int, default=-1)
    o = p.parse_args()
    if o.supersample < 1 or o.width < 16 or o.height < 16 or o.radius_px <= 0:
        raise SystemExit("render_drum_dump: --supersample >= 1, an image of at least 16 x 16 and --radius-px > 0")
    cam = Camera(o)
    base = background(cam, o, o.supersample)
    writer = None
    folder = not o.out.endswith((".mp4", ".mkv"))
    tmp = None
    if folder:
        os.makedirs(o.out, exist_ok=True)
    else:
        tmp = os.path.join(os.path.dirname(os.path.abspath(o.out)), "." + os.path.basename(o.out) + ".part.mp4")
        writer = subprocess.Popen(
            ["ffmpeg", "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "gray", "-s", f"{o.width}x{o.height}",
             "-r", f"{o.fps:g}", "-i", "-", "-c:v", "libx264", "-preset", "medium", "-crf", f"{o.crf:g}", "-pix_fmt", "yuv420p",
             "-movflags", "+faststart", tmp], stdin=subprocess.PIPE)
    n = 0
    for step, cols in read_dump(o.dump):
        if 0 <= o.max_frames <= n:
            break
        frame = render(cols, cam, o, n, base)
        if folder:
            import cv2
            cv2.imwrite(os.path.join(o.out, f"frame_{n:04d}.png"), frame)
        else:
            writer.stdin.write(frame.tobytes())
        n += 1
    if writer is not None:
        writer.stdin.close()
        if writer.wait() != 0:
            raise SystemExit("render_drum_dump: ffmpeg failed")
        os.replace(tmp, o.out)
    print(f"{o.out}: {n} frames {o.width}x{o.height}, drum centre ({o.cx:g}, {o.cy:g}) px, inner radius {o.radius_px:g} px"
          + (f", back plate {cam.back_radius_px():.2f} px" if cam.f else ""))


if __name__ == "__main__":
    main()
