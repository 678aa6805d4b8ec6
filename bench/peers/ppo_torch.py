#!/usr/bin/env python3
"""PyTorch peer of `ogmp bench ppo`: the same network and the same PPO update, rsl_rl-style.

Network (rsl_rl ActorCriticRecurrent): a 1-layer torch.nn.LSTM (or GRU) of --hidden units in
front of each of the actor and critic MLPs [200, 100] with ELU; separate actor and critic
memories; a state-independent action std. Update (rsl_rl PPO with the recurrent minibatch
generator, v2.x): GAE, advantages normalised over the rollout, split_and_pad_trajectories over
the whole rollout, minibatches of num_envs / num_mini_batches whole envs in env order, the
memories run over the padded trajectories from the stored hidden states and the outputs are
unpadded, clipped surrogate + clipped value loss, adaptive-KL learning rate per minibatch,
separate gradient-norm clips for actor and critic, Adam. Synthetic data as in the C++ bench:
normal observations, episodes ending with probability 1 / --episode-steps.

Timed: the rollout inference (per step: observation normalisation, actor + critic memory
steps, sampling, hidden-state storage, resets) and the update (GAE + epochs). Medians of
--rounds after one warm-up. Thread settings (docs/performance.md, "rsl_rl and PyTorch on this machine"): torch.set_num_threads(K);
Debian's torch does not pass that on to OpenBLAS, so OPENBLAS_NUM_THREADS must be set by the
caller (the C++ bench sets it to 1, the fastest setting measured on these machines).
"""
import argparse
import json
import os
import statistics
import time

import torch
import torch.nn as nn


def split_and_pad_trajectories(tensor, dones):
    """rsl_rl/utils/utils.py: [T, N, ...] -> padded [T, n_traj, ...] and masks [T, n_traj]."""
    dones = dones.clone()
    dones[-1] = 1
    flat_dones = dones.transpose(1, 0).reshape(-1, 1)
    done_indices = torch.cat((flat_dones.new_tensor([-1], dtype=torch.int64), flat_dones.nonzero()[:, 0]))
    trajectory_lengths = done_indices[1:] - done_indices[:-1]
    trajectories = torch.split(tensor.transpose(1, 0).flatten(0, 1), trajectory_lengths.tolist())
    trajectories = trajectories + (torch.zeros(tensor.shape[0], *tensor.shape[2:]),)  # pad to T
    padded = torch.nn.utils.rnn.pad_sequence(trajectories)[:, :-1]
    masks = trajectory_lengths > torch.arange(0, tensor.shape[0]).unsqueeze(1)
    return padded, masks


def unpad_trajectories(trajectories, masks):
    return trajectories.transpose(1, 0)[masks.transpose(1, 0)].view(-1, trajectories.shape[0], trajectories.shape[-1]).transpose(1, 0)


class Memory(nn.Module):
    def __init__(self, kind, inputs, hidden):
        super().__init__()
        self.rnn = (nn.LSTM if kind == "lstm" else nn.GRU)(input_size=inputs, hidden_size=hidden, num_layers=1)
        self.hidden_states = None

    def forward(self, x, masks=None, hidden_states=None):
        if masks is not None:  # update: padded trajectories
            out, _ = self.rnn(x, hidden_states)
            return unpad_trajectories(out, masks)
        out, self.hidden_states = self.rnn(x.unsqueeze(0), self.hidden_states)
        return out

    def reset(self, dones):
        states = self.hidden_states if isinstance(self.hidden_states, tuple) else (self.hidden_states,)
        for h in states:
            h[..., dones == 1, :] = 0.0


def mlp(inputs, outputs):
    return nn.Sequential(nn.Linear(inputs, 200), nn.ELU(), nn.Linear(200, 100), nn.ELU(), nn.Linear(100, outputs))


class ActorCriticRecurrent(nn.Module):
    def __init__(self, kind, obs, actions, hidden):
        super().__init__()
        self.memory_a = Memory(kind, obs, hidden)
        self.memory_c = Memory(kind, obs, hidden)
        self.actor = mlp(hidden, actions)
        self.critic = mlp(hidden, 1)
        self.std = nn.Parameter(torch.ones(actions))

    def distribution(self, obs, masks=None, hidden_states=None):
        mean = self.actor(self.memory_a(obs, masks, hidden_states).squeeze(0))
        return torch.distributions.Normal(mean, mean * 0.0 + self.std)

    def evaluate(self, obs, masks=None, hidden_states=None):
        return self.critic(self.memory_c(obs, masks, hidden_states).squeeze(0))

    def actor_parameters(self):
        return list(self.memory_a.parameters()) + list(self.actor.parameters()) + [self.std]

    def critic_parameters(self):
        return list(self.memory_c.parameters()) + list(self.critic.parameters())


class Normalizer:
    """rsl_rl EmpiricalNormalization: running mean/var, eps 1e-2."""

    def __init__(self, dim):
        self.mean, self.var, self.count = torch.zeros(dim), torch.ones(dim), 0

    def __call__(self, x):
        n = x.shape[0]
        batch_mean, batch_var = x.mean(0), x.var(0, unbiased=False)
        total = self.count + n
        delta = batch_mean - self.mean
        self.mean = self.mean + delta * (n / total)
        self.var = (self.var * self.count + batch_var * n + delta.square() * (self.count * n / total)) / total
        self.count = total
        return (x - self.mean) / (self.var.sqrt() + 1e-2)


def stored_states(states, kind):
    """Hidden states as stored per step: LSTM (h, c), GRU (h,), each [1, N, H]."""
    return tuple(s.clone() for s in (states if kind == "lstm" else (states,)))


class Bench:
    def __init__(self, a):
        self.a = a
        torch.manual_seed(1)
        self.policy = ActorCriticRecurrent(a.memory, a.obs, a.actions, a.hidden)
        self.optimizer = torch.optim.Adam(self.policy.parameters(), lr=1e-4)
        self.lr, self.desired_kl, self.clip = 1e-4, 0.008, 0.2
        self.normalizer = Normalizer(a.obs)
        self.generator = torch.Generator().manual_seed(2)

    def rollout(self):
        """Collects T steps; returns the timed inference seconds and the storage."""
        a, n, t_steps = self.a, self.a.envs, self.a.steps
        raw_obs = torch.randn(t_steps + 1, n, a.obs, generator=self.generator)  # the "env", untimed
        dones = (torch.rand(t_steps, n, generator=self.generator) < 1.0 / a.episode_steps).float()
        rewards = 0.1 * torch.randn(t_steps, n, generator=self.generator)
        s = {k: [] for k in ("obs", "actions", "log_prob", "values", "mu", "sigma", "h_a", "h_c")}
        seconds = 0.0
        with torch.inference_mode():
            for t in range(t_steps):
                t0 = time.perf_counter()
                obs = self.normalizer(raw_obs[t])
                if self.policy.memory_a.hidden_states is not None:
                    s["h_a"].append(stored_states(self.policy.memory_a.hidden_states, a.memory))
                    s["h_c"].append(stored_states(self.policy.memory_c.hidden_states, a.memory))
                else:
                    zero = torch.zeros(1, n, a.hidden)
                    s["h_a"].append(tuple(zero.clone() for _ in range(2 if a.memory == "lstm" else 1)))
                    s["h_c"].append(tuple(zero.clone() for _ in range(2 if a.memory == "lstm" else 1)))
                dist = self.policy.distribution(obs)
                actions = dist.sample()
                s["obs"].append(obs)
                s["actions"].append(actions)
                s["log_prob"].append(dist.log_prob(actions).sum(-1))
                s["mu"].append(dist.mean)
                s["sigma"].append(dist.stddev)
                s["values"].append(self.policy.evaluate(obs).squeeze(-1))
                self.policy.memory_a.reset(dones[t])
                self.policy.memory_c.reset(dones[t])
                seconds += time.perf_counter() - t0
            t0 = time.perf_counter()
            # Bootstrap value with the critic's state saved and restored (rsl_rl compute_returns).
            saved = stored_states(self.policy.memory_c.hidden_states, a.memory)
            last_values = self.policy.evaluate(self.normalizer(raw_obs[t_steps])).squeeze(-1)
            self.policy.memory_c.hidden_states = saved if a.memory == "lstm" else saved[0]
            seconds += time.perf_counter() - t0
        storage = {k: torch.stack(v) for k, v in s.items() if k not in ("h_a", "h_c")}
        for k in ("h_a", "h_c"):  # [T, 1, N, H] per state tensor
            storage[k] = [torch.stack([step[i] for step in s[k]]) for i in range(len(s[k][0]))]
        storage.update(dones=dones, rewards=rewards, last_values=last_values)
        return seconds, storage

    def compute_returns(self, s, gamma=0.99, lam=0.95):
        advantages = torch.zeros_like(s["rewards"])
        next_adv = torch.zeros(self.a.envs)
        for t in reversed(range(self.a.steps)):
            next_values = s["last_values"] if t == self.a.steps - 1 else s["values"][t + 1]
            not_done = 1.0 - s["dones"][t]
            delta = s["rewards"][t] + not_done * gamma * next_values - s["values"][t]
            next_adv = delta + not_done * gamma * lam * next_adv
            advantages[t] = next_adv
        s["returns"] = advantages + s["values"]
        s["advantages"] = (advantages - advantages.mean()) / (advantages.std() + 1e-8)

    def update(self, s):
        a = self.a
        self.compute_returns(s)
        padded_obs, traj_masks = split_and_pad_trajectories(s["obs"], s["dones"])
        mbs = a.envs // a.minibatches
        last_was_done = torch.zeros_like(s["dones"], dtype=torch.bool)
        last_was_done[1:] = s["dones"][:-1] > 0
        last_was_done[0] = True
        for _ in range(a.epochs):
            first_traj = 0
            for i in range(a.minibatches):
                start, stop = i * mbs, (i + 1) * mbs
                last_traj = first_traj + int(last_was_done[:, start:stop].sum())
                masks = traj_masks[:, first_traj:last_traj]
                obs = padded_obs[:, first_traj:last_traj]
                # Initial hidden state of every trajectory: the stored state at its first step.
                lwd = last_was_done.permute(1, 0)[start:stop]
                h_a = [h.permute(2, 0, 1, 3)[start:stop][lwd].transpose(1, 0).contiguous() for h in s["h_a"]]
                h_c = [h.permute(2, 0, 1, 3)[start:stop][lwd].transpose(1, 0).contiguous() for h in s["h_c"]]
                h_a = tuple(h_a) if a.memory == "lstm" else h_a[0]
                h_c = tuple(h_c) if a.memory == "lstm" else h_c[0]
                first_traj = last_traj
                actions, old_logp = s["actions"][:, start:stop], s["log_prob"][:, start:stop]
                old_mu, old_sigma = s["mu"][:, start:stop], s["sigma"][:, start:stop]
                target_values, returns = s["values"][:, start:stop], s["returns"][:, start:stop]
                adv = s["advantages"][:, start:stop]

                dist = self.policy.distribution(obs, masks, h_a)
                logp = dist.log_prob(actions).sum(-1)
                values = self.policy.evaluate(obs, masks, h_c).squeeze(-1)
                mu, sigma, entropy = dist.mean, dist.stddev, dist.entropy().sum(-1)
                with torch.inference_mode():
                    kl = torch.sum(torch.log(sigma / old_sigma + 1e-5)
                                   + (old_sigma.square() + (old_mu - mu).square()) / (2.0 * sigma.square()) - 0.5, -1).mean()
                    if kl > 2.0 * self.desired_kl:
                        self.lr = max(1e-5, self.lr / 1.5)
                    elif 0.0 < kl < self.desired_kl / 2.0:
                        self.lr = min(1e-2, self.lr * 1.5)
                    for group in self.optimizer.param_groups:
                        group["lr"] = self.lr
                ratio = torch.exp(logp - old_logp)
                surrogate = torch.max(-adv * ratio, -adv * torch.clamp(ratio, 1.0 - self.clip, 1.0 + self.clip)).mean()
                clipped = target_values + (values - target_values).clamp(-self.clip, self.clip)
                value_loss = torch.max((values - returns).square(), (clipped - returns).square()).mean()
                loss = surrogate + 1.0 * value_loss - 0.0 * entropy.mean()
                self.optimizer.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(self.policy.actor_parameters(), 1.0)
                nn.utils.clip_grad_norm_(self.policy.critic_parameters(), 1.0)
                self.optimizer.step()
        return int(traj_masks.shape[1])


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for name, default in (("envs", 4096), ("steps", 32), ("obs", 41), ("actions", 12), ("threads", 1), ("hidden", 128),
                          ("epochs", 5), ("minibatches", 4), ("episode_steps", 450), ("rounds", 3)):
        p.add_argument("--" + name.replace("_", "-"), type=int, default=default)
    p.add_argument("--memory", choices=("lstm", "gru"), default="lstm")
    p.add_argument("--json", default="")
    a = p.parse_args()
    torch.set_num_threads(a.threads)
    bench = Bench(a)
    learn, infer, trajectories = [], [], []
    for r in range(a.rounds + 1):
        print(f"ppo_torch: iteration {r + 1}/{a.rounds + 1}{' (warm-up)' if r == 0 else ''}", flush=True)
        t_infer, storage = bench.rollout()
        t0 = time.perf_counter()
        trajectories.append(bench.update(storage))
        t_learn = time.perf_counter() - t0
        if r > 0:
            learn.append(t_learn)
            infer.append(t_infer)
    samples = a.envs * a.steps
    blas = os.path.realpath("/usr/lib/x86_64-linux-gnu/libblas.so.3")
    result = {
        "torch_version": torch.__version__, "blas": blas, "torch_threads": torch.get_num_threads(),
        "blas_threads": os.environ.get("OPENBLAS_NUM_THREADS", "unset"),
        "envs": a.envs, "steps": a.steps, "memory": a.memory, "hidden": a.hidden, "rounds": a.rounds,
        "padded_trajectories_per_update": trajectories[-1],
        "update_seconds_median": statistics.median(learn), "update_seconds_all": learn,
        "update_samples_per_s": samples / statistics.median(learn),
        "inference_seconds_median": statistics.median(infer),
        "inference_samples_per_s": samples / statistics.median(infer),
    }
    print(json.dumps(result, indent=2))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(result, f, indent=2)


if __name__ == "__main__":
    main()
