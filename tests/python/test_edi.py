"""`import edi`: levels, episodes, batches, the Gymnasium-style Env and Python minds.

Run by ctest (tests/CMakeLists.txt) with PYTHONPATH=build/python and EDI_SOURCE_DIR and
EDI_BINARY set; each TestCase class is a ctest of its own.
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

import edi

SOURCE = os.environ.get("EDI_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("EDI_BINARY", os.path.join(SOURCE, "build", "edi"))
EXAMPLES = os.path.join(SOURCE, "examples", "python")
sys.path.insert(0, EXAMPLES)


def level(name):
    return os.path.join(SOURCE, "levels", name + ".json")


def cli(*args):
    return subprocess.run([BINARY, *args], cwd=SOURCE, capture_output=True, text=True)


def without_wall_time(doc):
    doc = dict(doc)
    doc.pop("wall_time_s", None)
    return doc


class TestLevel(unittest.TestCase):
    def test_bad_level_raises_the_cli_message(self):
        bad = os.path.join(SOURCE, "tests", "data", "bad_levels", "duplicate_key.json")
        with self.assertRaises(edi.LevelError) as caught:
            edi.Level(bad)
        r = cli("run", bad)
        self.assertEqual(r.returncode, 2)
        self.assertEqual(str(caught.exception), r.stderr.strip())
        self.assertIsInstance(caught.exception, ValueError)

    def test_missing_file_is_a_level_error(self):
        with self.assertRaises(edi.LevelError) as caught:
            edi.Level(os.path.join(SOURCE, "levels", "nope.json"))
        self.assertIn("nope.json", str(caught.exception))

    def test_run_is_the_cli_episode(self):
        lv = edi.Level(level("room5"))
        self.assertEqual(lv.name, "room5")
        doc = lv.run(seed=2)
        r = cli("run", level("room5"), "--seed", "2", "--json", "--quiet")
        self.assertEqual(without_wall_time(doc), without_wall_time(json.loads(r.stdout)))
        self.assertEqual(doc["mind"], "fuzzy")
        self.assertTrue(doc["passed"])

    def test_unknown_mind_is_a_clear_error(self):
        with self.assertRaises(ValueError) as caught:
            edi.Level(level("empty_room")).run(mind="nope")
        self.assertIn("found 'nope', expected fuzzy", str(caught.exception))
        with self.assertRaises(ValueError):
            edi.Level(level("empty_room")).run(mind=42)

    def test_ctrl_c_stops_a_long_run_with_keyboard_interrupt(self):
        code = ("import edi, sys\nprint('start', flush=True)\ntry:\n"
                "    edi.batch(['levels/coffee_run.json'], range(1, 50), jobs=2)\n"
                "except KeyboardInterrupt:\n    print('interrupted', flush=True)\n    sys.exit(7)\n")
        p = subprocess.Popen([sys.executable, "-c", code], cwd=SOURCE, stdout=subprocess.PIPE, text=True,
                             env=dict(os.environ))
        self.assertEqual(p.stdout.readline().strip(), "start")
        import signal
        import time
        time.sleep(1.0)
        p.send_signal(signal.SIGINT)
        out, _ = p.communicate(timeout=20)
        self.assertEqual(p.returncode, 7)
        self.assertIn("interrupted", out)

    def test_minds_lists_the_registry(self):
        self.assertEqual(edi.minds()[:2], ["fuzzy", "wander"])


class TestBatch(unittest.TestCase):
    def test_two_minds_in_level_mind_seed_order(self):
        docs = edi.batch([level("empty_room"), edi.Level(level("room5"))], seeds=range(1, 3), jobs=2,
                         mind=["fuzzy", "wander"])
        self.assertEqual([(d["level"], d["mind"], d["seed"]) for d in docs],
                         [(l, m, s) for l in ("empty_room", "room5") for m in ("fuzzy", "wander") for s in (1, 2)])
        # The same episodes as one at a time.
        one = edi.Level(level("room5")).run(seed=2, mind="wander")
        self.assertEqual(without_wall_time(docs[-1]), without_wall_time(one))

    def test_a_python_mind_among_c_plus_plus_ones(self):
        controller = os.path.join(EXAMPLES, "potential_field.py")
        docs = edi.batch(level("room5"), [1, 2], jobs=2, mind=["fuzzy", "python:" + controller])
        self.assertEqual([d["mind"] for d in docs], ["fuzzy", "fuzzy", "python:" + controller, "python:" + controller])
        self.assertTrue(all(d["passed"] for d in docs))

    def test_bad_arguments(self):
        with self.assertRaises(ValueError):
            edi.batch([], [1])
        with self.assertRaises(ValueError):
            edi.batch(level("empty_room"), [-1])
        with self.assertRaises(ValueError):
            edi.batch(level("empty_room"), [1], jobs=0)
        with self.assertRaises(ValueError):
            edi.batch([3.5], [1])


class TestEnv(unittest.TestCase):
    def rollout(self, seed, actions):
        env = edi.Env(level("room5"))
        obs, info = env.reset(seed=seed)
        seen = [obs]
        for a in actions:
            obs, reward, terminated, truncated, info = env.step(a)
            seen.append((obs, reward, terminated, truncated))
        return seen

    def test_reset_and_step_are_deterministic(self):
        actions = [(0.4, 0.3 * math.sin(k / 10)) for k in range(300)]
        a = self.rollout(3, actions)
        b = self.rollout(3, actions)
        self.assertEqual(a, b)
        c = self.rollout(4, actions)
        self.assertNotEqual([o[0]["sonar"] for o in a[1:]], [o[0]["sonar"] for o in c[1:]])

    def test_observation_is_the_perception_only(self):
        env = edi.Env(level("coffee_run"))
        obs, info = env.reset(seed=1)
        self.assertEqual(set(obs), {"t", "sonar", "odometry", "cup"})
        self.assertEqual(len(obs["sonar"]), len(info["body"]["sonar_mounts"]))
        self.assertAlmostEqual(obs["t"], 0.1)
        self.assertIs(obs["cup"], False)  # the load cell: no coffee yet
        self.assertEqual(info["task"]["kind"], "fetch")
        self.assertIn(info["task"]["pickup"], info["map"]["places"])
        self.assertEqual(info["control_dt_s"], 0.1)
        # Odometry starts at the believed start pose.
        self.assertEqual(obs["odometry"], info["start"])
        obs2, *_ = env.step((0.3, 0.0))
        self.assertAlmostEqual(obs2["t"], 0.2)
        self.assertGreater(obs2["odometry"][1], obs["odometry"][1])  # it drove (heading 90 deg: +y)

    def test_a_reached_goal_terminates_with_the_pass_bonus(self):
        import potential_field
        env = edi.Env(level("room5"))
        obs, info = env.reset(seed=1)
        potential_field.reset(info)
        total, steps = 0.0, 0
        while True:
            obs, reward, terminated, truncated, info = env.step(potential_field.act(obs))
            total += reward
            steps += 1
            if terminated or truncated:
                break
        self.assertTrue(terminated)
        self.assertFalse(truncated)
        self.assertTrue(info["passed"])
        self.assertTrue(info["episode"]["passed"])
        self.assertEqual(info["episode"]["mind"], "python")
        self.assertGreater(reward, 0.99)  # the last step's +1
        self.assertTrue(all(c["passed"] for c in info["checks"]))
        self.assertGreater(total, 10.0)  # metres of progress from the start, and the bonus
        with self.assertRaises(RuntimeError):
            env.step((0.0, 0.0))  # over: reset first

    def test_standing_still_is_truncated_at_the_time_limit(self):
        env = edi.Env(level("room5"))
        env.reset(seed=1)
        steps = 0
        while True:
            obs, reward, terminated, truncated, info = env.step((0.0, 0.0))
            steps += 1
            if terminated or truncated:
                break
        self.assertTrue(truncated)
        self.assertFalse(terminated)
        self.assertFalse(info["passed"])
        self.assertAlmostEqual(info["t"], 240.0, places=6)
        self.assertEqual(steps, 2399)

    def test_a_collision_costs_one(self):
        env = edi.Env(level("empty_room"))
        env.reset(seed=1)
        rewards = []
        for _ in range(400):  # full speed ahead, into the wall
            obs, reward, terminated, truncated, info = env.step((10.0, 0.0))
            rewards.append(reward)
        self.assertGreaterEqual(info["collisions"], 1)
        self.assertLess(min(rewards), -0.5)

    def test_bad_actions(self):
        env = edi.Env(level("empty_room"))
        with self.assertRaises(RuntimeError):
            env.step((0.0, 0.0))  # before reset
        env.reset(seed=1)
        for bad in [(float("nan"), 0.0), (0.1, float("inf")), (1.0,), (1.0, 2.0, 3.0), "ab", None, ("a", 0)]:
            with self.assertRaises(ValueError, msg=repr(bad)) as caught:
                env.step(bad)
            self.assertIn("expected two finite numbers", str(caught.exception))
        env.step([0.1, 0.0])  # a list does as well as a tuple

    def test_actions_are_clipped_to_the_limits(self):
        a = self.rollout(1, [(100.0, 0.0)] * 30)
        b = self.rollout(1, [(edi.Env(level("room5")).action_high[0], 0.0)] * 30)
        self.assertEqual(a, b)

    def test_bad_constructor_arguments(self):
        with self.assertRaises(ValueError):
            edi.Env(level("room5"), render_mode="video")
        with self.assertRaises(edi.LevelError):
            edi.Env(level("nope"))

    def test_render_gives_a_png(self):
        env = edi.Env(level("room5"))
        env.reset(seed=1)
        png = env.render()
        self.assertEqual(png[:8], b"\x89PNG\r\n\x1a\n")
        env.step((0.5, 0.0))
        self.assertNotEqual(env.render(), png)

    def test_render_gives_an_array_where_numpy_is(self):
        try:
            import numpy  # noqa: F401
        except ImportError:
            self.skipTest("numpy is not installed (python3-numpy)")
        env = edi.Env(level("room5"), render_mode="rgb_array")
        env.reset(seed=1)
        img = env.render()
        self.assertEqual(img.ndim, 3)
        self.assertEqual(img.shape[2], 3)

    def test_record_writes_what_edi_run_record_does(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "rec")
            with edi.Env(level("empty_room"), record=out, fps=2) as env:
                env.reset(seed=1)
                done = False
                while not done:
                    _, _, terminated, truncated, _ = env.step((0.2, 0.1))
                    done = terminated or truncated
            self.assertTrue(os.path.exists(os.path.join(out, "episode.json")))
            self.assertTrue(os.path.exists(os.path.join(out, "summary.png")))
            frames = os.listdir(os.path.join(out, "frames"))
            self.assertGreaterEqual(len(frames), 100)  # 2 a second for 60 s
            with open(os.path.join(out, "episode.json")) as f:
                self.assertEqual(json.load(f)["mind"], "python")


class TestPythonMind(unittest.TestCase):
    def test_a_callable_mind_is_the_same_as_the_file_from_the_cli(self):
        import potential_field
        controller = os.path.join(EXAMPLES, "potential_field.py")
        doc = edi.Level(level("room5")).run(seed=1, mind=potential_field)
        r = cli("run", level("room5"), "--mind", "python:" + controller, "--json", "--quiet")
        self.assertEqual(r.returncode, 0, r.stderr)
        cli_doc = json.loads(r.stdout)
        self.assertEqual(doc["metrics"]["state_hash"], cli_doc["metrics"]["state_hash"])
        self.assertEqual(cli_doc["mind"], "python:" + controller)

    def test_cli_python_mind_in_a_batch_table(self):
        controller = os.path.join(EXAMPLES, "braitenberg.py")
        r = cli("batch", level("empty_room"), "--seeds", "1..2", "--jobs", "2", "--mind",
                "fuzzy,python:" + controller)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(len(r.stdout.splitlines()), 4)
        self.assertIn("empty_room [python:" + controller + "]", r.stderr)
        self.assertIn("empty_room [fuzzy]", r.stderr)

    def test_cli_python_mind_errors_are_one_line_exit_2(self):
        with tempfile.TemporaryDirectory() as d:
            cases = {
                "raises.py": ("def act(obs):\n    return 1 / 0\n", "raises.py:2: act(obs) raised ZeroDivisionError"),
                "nan.py": ("def act(obs):\n    return (float('nan'), 0.0)\n", "act(obs) gave (nan, 0.0); expected"),
                "shape.py": ("def act(obs):\n    return 0.1\n", "act(obs) gave 0.1; expected two finite numbers"),
                "syntax.py": ("def act(obs:\n", "syntax.py:1: loading raised SyntaxError"),
                "no_act.py": ("x = 1\n", "has no act(obs)"),
                "reset.py": ("def reset(info):\n    info['nope']\ndef act(obs):\n    return 0, 0\n",
                             "reset.py:2: reset(info) raised KeyError"),
            }
            for name, (text, fragment) in cases.items():
                path = os.path.join(d, name)
                with open(path, "w") as f:
                    f.write(text)
                for args in (["run", level("empty_room")], ["batch", level("empty_room"), "--seeds", "1..3"]):
                    r = cli(*args, "--mind", "python:" + path)
                    self.assertEqual(r.returncode, 2, name + ": " + r.stderr)
                    self.assertEqual(len(r.stderr.strip().splitlines()), 1, name + ": " + r.stderr)
                    self.assertIn(fragment, r.stderr, name)
            r = cli("run", level("empty_room"), "--mind", "python:" + os.path.join(d, "missing.py"))
            self.assertEqual(r.returncode, 2)
            self.assertIn("expected python:FILE.py naming a Python file", r.stderr)

    def test_a_controller_exception_from_python_is_a_mind_error(self):
        def act(obs):
            raise KeyError("sonar")
        with self.assertRaises(edi.MindError) as caught:
            edi.Level(level("empty_room")).run(mind=act)
        self.assertIn("act(obs) raised KeyError", str(caught.exception))

    def test_each_episode_loads_the_file_afresh(self):
        # A controller that counts its calls in a global: were the module shared, the second
        # episode would start where the first ended and differ from it.
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "counter.py")
            with open(path, "w") as f:
                f.write("n = 0\ndef act(obs):\n    global n\n    n += 1\n    return (0.3, 0.5 if n < 50 else -0.5)\n")
            docs = edi.batch(level("empty_room"), [1, 1], mind="python:" + path)
            self.assertEqual(docs[0]["metrics"]["state_hash"], docs[1]["metrics"]["state_hash"])


class TestExamples(unittest.TestCase):
    def test_env_loop_example_runs_as_the_readme_shows(self):
        r = subprocess.run([sys.executable, os.path.join(EXAMPLES, "env_loop.py")], cwd=SOURCE, capture_output=True,
                           text=True, env=dict(os.environ))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("passed: True", r.stdout)

    def test_the_readme_python_example_runs_as_shown(self):
        with open(os.path.join(SOURCE, "README.md")) as f:
            readme = f.read()
        section = readme[readme.index("## Your own mind"):]
        code = section[section.index("```python\n") + len("```python\n"):]
        code = code[:code.index("```")]
        r = subprocess.run([sys.executable, "-c", code], cwd=SOURCE, capture_output=True, text=True,
                           env=dict(os.environ))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn(r.stdout.strip(), ("True", "False"))

    def test_the_baselines_do_what_they_say(self):
        wander = edi.Level(level("wander")).run(seed=1, mind="python:" + os.path.join(EXAMPLES, "braitenberg.py"))
        self.assertGreater(wander["metrics"]["path_length_m"], 40.0)
        self.assertEqual(wander["metrics"]["collisions"], 0)
        goto = edi.Level(level("room5")).run(seed=1, mind="python:" + os.path.join(EXAMPLES, "potential_field.py"))
        self.assertTrue(goto["passed"])


if __name__ == "__main__":
    unittest.main()
