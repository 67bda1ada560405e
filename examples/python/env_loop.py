"""A Gymnasium-style loop over an Edi level: the README's Python example.

    PYTHONPATH=build/python python3 examples/python/env_loop.py

The controller is the potential-field go-to of potential_field.py; any function of the
observation that returns (forward m/s, turn rad/s) will do.
"""
import os
import sys

import edi

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import potential_field  # noqa: E402

env = edi.Env("levels/room5.json")
obs, info = env.reset(seed=1)
potential_field.reset(info)          # the task, the prior map, the body
total = 0.0
while True:
    obs, reward, terminated, truncated, info = env.step(potential_field.act(obs))
    total += reward
    if terminated or truncated:
        break
print(f"passed: {info['passed']}  t = {info['t']:.1f} s  return = {total:.2f}")
for check in info["checks"]:
    print(f"  {check['name']:<24} {check['value']}  (limit {check['limit']})")
