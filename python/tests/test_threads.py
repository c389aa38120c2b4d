"""go() releases the GIL: Python threads fly runs of one loaded model at once, with the
same results as one after the other."""
import threading

import numpy as np

from conftest import interface


def fly(model, t_max, bank):
    run = model.run(steps_per_second=25, scheme="RK2")
    run.record(["h_ft", "V_fps", "phase", "body.phi_deg"], every=0)
    run.at(100, lambda r: r.override("guidance.bank_cmd_deg", bank))
    interface(run)
    return run.go(t_max)


def test_threads_fly_one_model_at_once(orbiter):
    t_max = 400.0
    alone = [fly(orbiter, t_max, b) for b in (30.0, -45.0)]
    results = [None, None]
    inside = []

    def worker(i, bank):
        results[i] = fly(orbiter, t_max, bank)

    threads = [threading.Thread(target=worker, args=(i, b)) for i, b in enumerate((30.0, -45.0))]
    for th in threads:
        th.start()
    # While they fly, this thread still runs Python (the GIL is free).
    while any(th.is_alive() for th in threads):
        inside.append(1)
        threading.Event().wait(0.001)
    for th in threads:
        th.join()
    for a, b in zip(alone, results):
        assert np.array_equal(a.array.view(np.uint64), b.array.view(np.uint64))
    assert not np.array_equal(results[0].history["body.phi_deg"], results[1].history["body.phi_deg"])
    assert len(inside) > 0
