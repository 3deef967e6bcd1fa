"""t03: run a world from Python and watch its agents and objects.

    PYTHONPATH=PREFIX/lib/python3/dist-packages python3 t03_run_world.py samples/worlds/grasp.world.json

Prints every mission event, then each agent's final state and each object's variables.
"""
import sys

import somod


def main(path: str) -> int:
    try:
        run = somod.Run(path)  # compiles the world: objects, meshes, bodies, missions
    except somod.Error as e:  # a world with errors does not run; e.diagnostics say why
        print(e, file=sys.stderr)
        return 2
    for event in run.run_to_end(max_ticks=30000):
        print("%8.2f s  %-6s %s" % (event.time, event.agent or "world", event.message))
    for agent in run.agents:
        print("%s: mission %s at (%.2f, %.2f) facing %.2f rad" %
              (agent.name, agent.mission_status, agent.x, agent.y, agent.yaw))
    for instance in run.instances:
        print("%s (%s): %s" % (instance.name, instance.class_name, instance.variables))
    return 0 if all(a.mission_status != "failed" for a in run.agents) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "samples/worlds/grasp.world.json"))
