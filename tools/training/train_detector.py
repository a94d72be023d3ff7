#!/usr/bin/python3
"""Trains Talon's single-class balloon detector on a `talon dataset` folder and exports ONNX.

PyTorch is used here only: the mission reads the exported ONNX through OpenCV's dnn module
(perception/detection/dnn_detector.hpp), so nothing of Python runs in flight. Debian's
python3-torch (1.13) and python3-torchvision, installed by tools/setup; run with /usr/bin/python3.

The network (about 60k parameters) is five 3x3 convolutions with batch norm and leaky ReLU,
three of them of stride 2, and a 1x1 head: a 20 x 16 grid over a 160 x 128 input, one box per
cell, YOLOv5's parametrisation (centre offset 2 sigmoid - 0.5 of a cell, size (2 sigmoid)^2
times a 12 px anchor). The box decoding is inside the exported graph, with only the elementwise
operations OpenCV 4.6 imports (Sigmoid, Mul, Add with constant tensors, Reshape, Transpose),
so the output is [1, 320, 6] rows of [cx, cy, w, h, objectness, class] in input pixels:
YoloOutputLayout::kInputPixelsObjectness, the layout DnnDetector decodes. Images are stretched
to the input, RGB in [0, 1], as DnnDetector's blobFromImage does (swap_rb, scale 1/255).

  /usr/bin/python3 tools/training/train_detector.py --data out/ds --out model.onnx --minutes 20
"""
import argparse
import json
import math
import os
import random
import sys
import time

import numpy as np
import torch
import torch.nn as nn
from PIL import Image

INPUT_W, INPUT_H, STRIDE, ANCHOR_PX = 160, 128, 8, 12.0
GRID_W, GRID_H = INPUT_W // STRIDE, INPUT_H // STRIDE


def conv(c_in, c_out, stride):
    return nn.Sequential(nn.Conv2d(c_in, c_out, 3, stride, 1, bias=False), nn.BatchNorm2d(c_out),
                         nn.LeakyReLU(0.1))


class BalloonNet(nn.Module):
    def __init__(self):
        super().__init__()
        self.body = nn.Sequential(conv(3, 8, 2), conv(8, 16, 2), conv(16, 32, 2), conv(32, 64, 1),
                                  conv(64, 64, 1))
        self.head = nn.Conv2d(64, 6, 1)
        # Constants of the in-graph decoding: out = a * s + c * s^2 + b per row and column,
        # s = sigmoid(raw). Columns cx, cy: a = 2 stride, b = (cell - 0.5) stride; w, h:
        # c = 4 anchor; objectness, class: a = 1.
        n = GRID_W * GRID_H
        gy, gx = torch.meshgrid(torch.arange(GRID_H), torch.arange(GRID_W), indexing="ij")
        a = torch.zeros(1, n, 6)
        b = torch.zeros(1, n, 6)
        c = torch.zeros(1, n, 6)
        a[..., 0:2] = 2 * STRIDE
        b[..., 0] = (gx.reshape(-1).float() - 0.5) * STRIDE
        b[..., 1] = (gy.reshape(-1).float() - 0.5) * STRIDE
        c[..., 2:4] = 4 * ANCHOR_PX
        a[..., 4:6] = 1
        self.register_buffer("a", a)
        self.register_buffer("b", b)
        self.register_buffer("c", c)
        with torch.no_grad():  # start with few cells claiming a balloon
            self.head.bias[4] = -4.0

    def raw(self, x):
        """[B, 320, 6] logits, cells in row-major order."""
        y = self.head(self.body(x))
        return y.reshape(y.shape[0], 6, GRID_W * GRID_H).transpose(1, 2)

    def forward(self, x):
        s = torch.sigmoid(self.raw(x))
        return s * self.a + s * s * self.c + self.b


def load_dataset(folder):
    """Images stretched to the input (uint8 [N, 3, H, W], RGB) and their boxes in input px."""
    names = sorted(f[:-4] for f in os.listdir(os.path.join(folder, "labels")) if f.endswith(".txt"))
    if not names:
        sys.exit(f"train_detector: no labels in {folder}/labels (make one with `talon dataset`)")
    images = np.zeros((len(names), 3, INPUT_H, INPUT_W), np.uint8)
    boxes = []
    for i, name in enumerate(names):
        image = Image.open(os.path.join(folder, "images", name + ".png")).convert("RGB")
        image = image.resize((INPUT_W, INPUT_H), Image.BILINEAR)
        images[i] = np.asarray(image).transpose(2, 0, 1)
        rows = []
        with open(os.path.join(folder, "labels", name + ".txt")) as f:
            for line in f:
                _, cx, cy, w, h = map(float, line.split())
                rows.append((cx * INPUT_W, cy * INPUT_H, w * INPUT_W, h * INPUT_H))
        boxes.append(rows)
    return torch.from_numpy(images), boxes, names


def targets(batch_boxes, flips):
    """Per cell: whether a balloon's centre is in it, and its box; one balloon per cell."""
    n = GRID_W * GRID_H
    obj = torch.zeros(len(batch_boxes), n)
    box = torch.zeros(len(batch_boxes), n, 4)
    for k, rows in enumerate(batch_boxes):
        for cx, cy, w, h in rows:
            if flips[k]:
                cx = INPUT_W - cx
            gx = min(GRID_W - 1, max(0, int(cx // STRIDE)))
            gy = min(GRID_H - 1, max(0, int(cy // STRIDE)))
            cell = gy * GRID_W + gx
            obj[k, cell] = 1
            box[k, cell] = torch.tensor([cx, cy, max(w, 1.0), max(h, 1.0)])
    return obj, box


def loss_of(model, images, obj_t, box_t):
    raw = model.raw(images)
    s = torch.sigmoid(raw)
    pred = s * model.a + s * s * model.c + model.b
    bce = nn.functional.binary_cross_entropy_with_logits
    # Few cells hold a balloon: weight them up so the empty sky does not drown them.
    obj_loss = bce(raw[..., 4], obj_t, pos_weight=torch.tensor(20.0))
    pos = obj_t > 0
    if pos.any():
        p, t = pred[pos], box_t[pos]
        wh = t[:, 2:4]
        centre = (((p[:, 0:2] - t[:, 0:2]) / wh) ** 2).sum(1).mean()
        size = ((torch.log(p[:, 2:4] + 1e-3) - torch.log(wh)) ** 2).sum(1).mean()
        cls = bce(raw[..., 5][pos], torch.ones(int(pos.sum())))
    else:
        centre = size = cls = torch.zeros(())
    return obj_loss + centre + 0.5 * size + 0.1 * cls


def export_onnx(model, path):
    model.eval()
    torch.onnx.export(model, torch.zeros(1, 3, INPUT_H, INPUT_W), path, opset_version=11,
                      input_names=["images"], output_names=["detections"],
                      do_constant_folding=True)


def write_probe(model, folder, onnx_path):
    """The first image, stretched to the input, as a PNG, and what the trained network makes
    of it: the C++ test feeds the PNG to DnnDetector (no resize at the input's size) and
    compares OpenCV's output with PyTorch's, so an export OpenCV misreads cannot pass."""
    first = sorted(os.listdir(os.path.join(folder, "images")))[0]
    image = Image.open(os.path.join(folder, "images", first)).convert("RGB")
    image = image.resize((INPUT_W, INPUT_H), Image.BILINEAR)
    image.save(onnx_path + ".probe.png")
    x = torch.from_numpy(np.asarray(image).transpose(2, 0, 1).copy()).float()[None] / 255.0
    model.eval()
    with torch.no_grad():
        np.savetxt(onnx_path + ".probe.txt", model(x)[0].numpy(), fmt="%.6f")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--data", required=True, help="a `talon dataset` folder")
    parser.add_argument("--out", required=True, help="ONNX file to write")
    parser.add_argument("--steps", type=int, default=0, help="stop after this many steps (0: none)")
    parser.add_argument("--minutes", type=float, default=0, help="stop after this long (0: none)")
    parser.add_argument("--batch", type=int, default=16)
    parser.add_argument("--lr", type=float, default=3e-3)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--report", help="JSON file for the run's figures (losses, images/s)")
    parser.add_argument("--require-loss-fall", action="store_true",
                        help="exit 1 unless the last steps' mean loss is below the first steps'")
    args = parser.parse_args()
    if args.steps <= 0 and args.minutes <= 0:
        parser.error("give --steps or --minutes")
    torch.manual_seed(args.seed)
    random.seed(args.seed)
    torch.set_num_threads(args.threads)
    images, boxes, names = load_dataset(args.data)
    print(f"train_detector: {len(names)} images, {sum(map(len, boxes))} boxes", file=sys.stderr)
    model = BalloonNet()
    parameters = sum(p.numel() for p in model.parameters())
    optimiser = torch.optim.AdamW(model.parameters(), lr=args.lr, weight_decay=1e-4)
    losses, seen, step = [], 0, 0
    start = time.monotonic()
    deadline = start + args.minutes * 60 if args.minutes > 0 else math.inf
    model.train()
    while (args.steps <= 0 or step < args.steps) and time.monotonic() < deadline:
        pick = [random.randrange(len(names)) for _ in range(args.batch)]
        flips = [random.random() < 0.5 for _ in pick]
        batch = images[pick].float() / 255.0
        for k, flip in enumerate(flips):
            if flip:
                batch[k] = batch[k].flip(-1)
        obj_t, box_t = targets([boxes[i] for i in pick], flips)
        loss = loss_of(model, batch, obj_t, box_t)
        optimiser.zero_grad()
        loss.backward()
        optimiser.step()
        losses.append(float(loss))
        seen += len(pick)
        step += 1
        if step % 20 == 0 or step == 1:
            rate = seen / (time.monotonic() - start)
            print(f"step {step} loss {np.mean(losses[-20:]):.4f} ({rate:.1f} images/s)",
                  file=sys.stderr)
    elapsed = time.monotonic() - start
    window = max(1, min(20, len(losses) // 4))
    first, last = float(np.mean(losses[:window])), float(np.mean(losses[-window:]))
    export_onnx(model, args.out)
    write_probe(model, args.data, args.out)
    report = {"steps": step, "images_seen": seen, "seconds": elapsed,
              "images_per_s": seen / elapsed, "first_loss": first, "final_loss": last,
              "parameters": parameters, "data": os.path.abspath(args.data), "onnx": args.out,
              "input": [INPUT_W, INPUT_H], "batch": args.batch, "lr": args.lr, "seed": args.seed}
    print(json.dumps(report))
    if args.report:
        with open(args.report, "w") as f:
            json.dump(report, f, indent=2)
    if args.require_loss_fall and not last < first:
        print(f"train_detector: the loss did not fall ({first:.4f} -> {last:.4f})", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
