"""The MuJoCo half of `npm run bench`: steps the simulator's own model exported by
`to_mjcf()` in MuJoCo and prints one JSON object with the median step time (µs)."""

import json
import time

import homunculus_sim as hs
import mujoco

human = hs.Human(seed=0)
model = mujoco.MjModel.from_xml_string(human.to_mjcf())
data = mujoco.MjData(model)
names = human.joint_names()
adr = [model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, n)] for n in names]
data.qpos[adr] = human.q
for _ in range(300):
    mujoco.mj_step(model, data)

batch, times = 200, []
for _ in range(31):
    t = time.perf_counter()
    mujoco.mj_step(model, data, nstep=batch)
    times.append((time.perf_counter() - t) * 1e6 / batch)
times.sort()
print(json.dumps({"mujoco_step_us": round(times[len(times) // 2], 3), "mujoco_version": mujoco.__version__}))
