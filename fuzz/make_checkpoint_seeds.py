#!/usr/bin/env python3
"""Writes the checkpoint seed corpus: small, valid checkpoints in the format of rl/checkpoint.cpp
(magic, version 1, named sections in name order, 64-bit FNV-1a of everything before it), with
the policy sections of a tiny feedforward and a tiny recurrent network, so that the fuzzer starts
from inputs that reach read_policy_sections. Run from the repository root."""
import os
import struct


def fnv1a64(data):
    h = 0xCBF29CE484222325
    for b in data:
        h ^= b
        h = (h * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def checkpoint(sections):
    out = b"OGMPCKPT" + struct.pack("<II", 1, len(sections))
    for name in sorted(sections):
        body = sections[name]
        out += struct.pack("<I", len(name)) + name.encode() + struct.pack("<Q", len(body)) + body
    return out + struct.pack("<Q", fnv1a64(out))


def mlp(inputs, hidden, outputs):
    n, prev = 0, inputs
    for h in hidden:
        n += (prev + 1) * h
        prev = h
    return n + (prev + 1) * outputs


def policy(obs, actions, hidden, memory=None, memory_hidden=0):
    spec = f"obs_dim {obs}\naction_dim {actions}\nactor_hidden {' '.join(map(str, hidden))}\n"
    spec += f"critic_hidden {' '.join(map(str, hidden))}\ninit_noise_std 1\n"
    mlp_in = obs
    params = 0
    if memory:
        spec += f"memory {memory}\nmemory_hidden {memory_hidden}\n"
        gates = 4 if memory == "lstm" else 3
        # Two memories (actor, critic): input and recurrent weights plus two biases per gate.
        params += 2 * gates * memory_hidden * (obs + memory_hidden + 2)
        mlp_in = memory_hidden
    params += mlp(mlp_in, hidden, actions) + actions + mlp(mlp_in, hidden, 1)
    return {
        "policy.spec": spec.encode(),
        "policy.params": struct.pack(f"<{params}f", *[0.01 * (i % 7) for i in range(params)]),
        "normalizer.mean": struct.pack(f"<{obs}d", *[0.0] * obs),
        "normalizer.var": struct.pack(f"<{obs}d", *[1.0] * obs),
        "normalizer.count": struct.pack("<d", 10.0),
        "config": b'task = "reach-avoid"\n',
    }


out_dir = os.path.join("fuzz", "corpus", "checkpoint")
os.makedirs(out_dir, exist_ok=True)
seeds = {
    "feedforward.ckpt": policy(3, 2, [4]),
    "two_layers.ckpt": policy(4, 1, [3, 2]),
    "gru.ckpt": policy(2, 1, [3], "gru", 2),
    "lstm.ckpt": policy(2, 1, [3], "lstm", 2),
    "text_only.ckpt": {"text": b"hello"},
    "empty.ckpt": {},
}
for name, sections in seeds.items():
    with open(os.path.join(out_dir, name), "wb") as f:
        f.write(checkpoint(sections))
