"""Worlds and runs from Python: load, compile, step, read agent and object state."""
import numpy as np
import pytest

import somod


def test_world_reads_and_round_trips(samples):
    path = samples / "worlds" / "grasp.world.json"
    world = somod.load_world(path)
    assert world.name == "grasp" and world.time_step == 0.02
    assert [o.name for o in world.objects] == ["counter", "cone", "cylinder", "sphere"]
    assert world.agents[0].perception.perceiver == "retina"
    assert world.agents[0].mission == "../missions/grasp.mission"
    assert somod.write_world(world) == path.read_text(encoding="utf-8")


def test_perception_pacing_round_trips(samples):
    world = somod.load_world(samples / "worlds" / "grasp.world.json")
    p = world.agents[0].perception
    assert (p.memory, p.refresh, p.saccade_interval) == (2.5, 1.0, 0.0)
    p.saccade_interval, p.refresh = 0.08, 0.5
    world.saccades_per_tick = 40
    text = somod.write_world(world)
    assert '"saccade_interval": 0.08' in text and '"refresh": 0.5' in text
    assert '"saccades_per_tick": 40' in text
    assert '"memory"' not in text
    again = somod.read_world_text(text).value
    assert again == world


def test_the_papers_grasp_experiment(samples):
    run = somod.Run(samples / "worlds" / "grasp.world.json")
    assert run.perceiver == "retina" and run.tick == 0
    assert run.model.classes == ["cone", "counter", "cylinder", "sphere"]
    held = set()
    events = []
    percepts = []
    while not run.missions_ended and run.tick < 20000:
        events += run.step(10)
        percepts += run.agent("ana").percepts
        for name in ("cone", "cylinder", "sphere"):
            if run.instance(name).variables["held"]:
                held.add(name)
                ana = run.agent("ana")
                assert ana.held_mass > 0 or ana.behaviour in ("grasp", "release")
    assert held == {"cone", "cylinder", "sphere"}
    assert any(e.kind == "task-started" for e in events)
    # Every percept says how sure its place is: a covariance whose largest deviation is its
    # error (docs/perception.md, "The visual memory").
    assert percepts
    for p in percepts:
        assert p.covariance.shape == (3, 3) and np.allclose(p.covariance, p.covariance.T)
        assert 0 < p.error < 1.0
        assert p.error == pytest.approx(np.sqrt(np.linalg.eigvalsh(p.covariance).max()))
        # Its class is the best of the looks' evidence fused, its confidence that one's share
        # (docs/perception.md, "Class evidence fused over looks").
        assert max(p.evidence.values()) == 0 and min(p.evidence.values()) >= -9
        if p.class_name:
            assert p.evidence[p.class_name] == 0
        assert p.confidence == pytest.approx(1 / sum(np.exp(list(p.evidence.values()))))
    ana = run.agent(0)
    assert ana.mission_status == "completed" and ana.failure == ""
    assert ana.pose.shape == (4, 4) and ana.pose[0, 3] == pytest.approx(ana.x)
    assert len(ana.arms) == 2 and ana.arms[0].fingers.shape == (16,)
    cone = run.instance("cone")
    assert cone.class_name == "cone" and cone.part_poses["body"].shape == (4, 4)
    assert np.allclose(cone.part_poses["body"][3], [0, 0, 0, 1])


def test_door_actions_and_enum_variables(samples):
    run = somod.Run(samples / "worlds" / "door.world.json", seed=3, perceiver="oracle")
    widest, states = 0.0, set()
    while not run.missions_ended and run.tick < 20000:
        run.step(5)
        door = run.instance("door")
        widest = max(widest, door.actions["swing"])
        states.add(door.variables["state"])
    assert states == {"closed", "open"}
    assert widest == pytest.approx(1.570796, abs=1e-3)


def test_a_world_built_in_python_runs(samples):
    world = somod.load_world(samples / "worlds" / "grasp.world.json")
    world.agents[0].pose.translation = (-2.0, 0.0, 0.0)
    world.objects = [o for o in world.objects if o.name in ("counter", "cone")]
    world.agents[0].mission = ""
    model = somod.compile_world(world)
    assert model.instances == ["counter", "cone"]
    run = somod.Run(model)
    run.step(3)
    assert run.tick == 3 and run.missions_ended
    assert run.agent("ana").x == pytest.approx(-2.0)
    assert run.agent("ana").mission_status == "idle"
