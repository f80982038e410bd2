"""`mamp view` under load (issue 14), on loopback only, every loop bounded in count and time:
  - 200 concurrent GETs (page, script, state, scene) and 20 concurrent plan requests, all at once:
    every one answered, the GETs 200, each plan request 200 (planned, and the plan validates) or
    409 (another plan was being computed, docs/viewer.md), at least one planned;
  - while a plan is being computed: the state still answers (busy), a second plan request and a
    goal edit are refused with 409;
  - a body above 1 MiB gets 413, one that is not UTF-8 400 with its place;
  - the server survives it all, and its memory after two rounds is within 10 % of before (not
    under ASan, whose quarantine keeps freed memory: MAMP_SANITIZED is set there).

usage: viewer_load_test.py MAMP SOURCE_DIR"""

import http.client
import json
import os
import re
import subprocess
import sys
import tempfile
import threading
import time

GETS = 200
PLANS = 20
TIMEOUT = 120  # seconds for any one request


class Failure(AssertionError):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


def request(port, method, path, body=None, timeout=TIMEOUT):
    """(status, body) of one request on a fresh connection."""
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=timeout)
    try:
        headers = {"Content-Type": "application/json"} if body is not None else {}
        connection.request(method, path, body=body, headers=headers)
        response = connection.getresponse()
        return response.status, response.read()
    finally:
        connection.close()


def resident_kib(pid):
    with open(f"/proc/{pid}/status") as f:
        return int(re.search(r"VmRSS:\s+(\d+) kB", f.read()).group(1))


def concurrently(jobs):
    """Runs every job on its own thread, all released at once; returns their results or errors."""
    results = [None] * len(jobs)
    barrier = threading.Barrier(len(jobs))

    def run(i, job):
        try:
            barrier.wait(timeout=30)
            results[i] = job()
        except Exception as error:  # noqa: BLE001 - reported with the others
            results[i] = error

    threads = [threading.Thread(target=run, args=(i, job), daemon=True)
               for i, job in enumerate(jobs)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=TIMEOUT + 60)
    check(not any(thread.is_alive() for thread in threads), "requests still running")
    return results


def load_round(port, mamp, scene, work, label):
    paths = ["/", "/viewer.js", "/viewer.css", "/api/state", "/api/scene.yaml"]
    gets = [lambda p=paths[i % len(paths)]: request(port, "GET", p) for i in range(GETS)]
    plans = [lambda: request(port, "POST", "/api/plan", json.dumps({"parallelize": True}))
             for _ in range(PLANS)]
    started = time.monotonic()
    results = concurrently(gets + plans)
    seconds = time.monotonic() - started
    errors = [r for r in results if isinstance(r, Exception)]
    check(not errors, f"{label}: {len(errors)} requests not answered, e.g. {errors[:3]}")
    get_statuses = [status for status, _ in results[:GETS]]
    check(all(s == 200 for s in get_statuses),
          f"{label}: GET statuses {sorted(set(get_statuses))}")
    plan_statuses = [status for status, _ in results[GETS:]]
    check(set(plan_statuses) <= {200, 409}, f"{label}: plan statuses {plan_statuses}")
    planned = [json.loads(body) for status, body in results[GETS:] if status == 200]
    check(planned, f"{label}: no plan request was answered with a plan")
    for answer in planned:
        check(answer["outcome"] == "planned" and answer["validation"]["valid"],
              f"{label}: {answer['outcome']}, {answer.get('validation')}")
    # The first plan, through `mamp validate` as well.
    plan_file = os.path.join(work, "plan.json")
    with open(plan_file, "w", encoding="utf-8") as f:
        json.dump(planned[0]["plan"], f)
    validated = subprocess.run([mamp, "validate", scene, plan_file], capture_output=True,
                               text=True)
    check(validated.returncode == 0, f"{label}: mamp validate: {validated.stdout}")
    print(f"{label}: {GETS} GETs all 200, {PLANS} plan requests: {plan_statuses.count(200)} "
          f"planned, {plan_statuses.count(409)} answered 409; {seconds:.2f} s", flush=True)


def busy_server(port):
    """A plan request and a goal edit while a plan runs are 409; the state still answers."""
    slow = json.dumps({"object_planner": "RRTConnect"})  # its unsolvable query runs to 1 s
    first = {}
    thread = threading.Thread(
        target=lambda: first.update(answer=request(port, "POST", "/api/plan", slow)), daemon=True)
    thread.start()
    deadline = time.monotonic() + 30
    while True:
        status, body = request(port, "GET", "/api/state")
        check(status == 200, f"state while planning: {status}")
        if json.loads(body)["busy"]:
            break
        check(time.monotonic() < deadline and thread.is_alive(), "the plan never showed as busy")
        time.sleep(0.01)
    started = time.monotonic()
    status, body = request(port, "POST", "/api/plan", "{}")
    check(status == 409, f"a second plan request while one runs: {status} {body[:200]}")
    check(b"being computed" in body, f"409 without the reason: {body}")
    status, body = request(port, "PUT", "/api/goals",
                           json.dumps({"goals": {"OBJ_1": [16.3, 12.25, 0]}}))
    check(status == 409, f"a goal edit while a plan runs: {status} {body[:200]}")
    answered = time.monotonic() - started
    thread.join(timeout=TIMEOUT)
    check("answer" in first and first["answer"][0] == 200, f"the running plan: {first}")
    print(f"while planning: state 200 (busy), plan 409, goals 409, in {answered:.3f} s",
          flush=True)


def bad_bodies(port):
    status, _ = request(port, "PUT", "/api/goals", "x" * (1 << 21))
    check(status == 413, f"a 2 MiB body: {status}, expected 413")
    status, body = request(port, "PUT", "/api/goals", b'{"goals": {"OBJ\xff": null}}')
    check(status == 400 and b"1:16" in body and b"UTF-8" in body,
          f"a body that is not UTF-8: {status} {body}")
    status, body = request(port, "POST", "/api/plan", "[" * 5000 + "]" * 5000)
    check(status == 400 and b"nested" in body, f"deep JSON: {status} {body[:200]}")
    print("bodies: 2 MiB 413, bad UTF-8 400 at 1:16, 5000-deep JSON 400", flush=True)


def main(mamp, source_dir):
    scene = os.path.join(source_dir, "scenes/koga1992.yaml")
    work = tempfile.mkdtemp(prefix="mamp-load-")
    process = subprocess.Popen([mamp, "view", scene, "--port", "0", "--time-limit", "1"],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        line = process.stdout.readline()
        match = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
        check(match, f"mamp view did not start: {line!r}")
        port = int(match.group(1))
        # Warm-up: a plan and a round of concurrent GETs, so that every server thread has run.
        check(request(port, "POST", "/api/plan", "{}")[0] == 200, "warm-up plan")
        concurrently([lambda: request(port, "GET", "/api/state") for _ in range(20)])
        before = resident_kib(process.pid)
        busy_server(port)
        bad_bodies(port)
        load_round(port, mamp, scene, work, "round 1")
        middle = resident_kib(process.pid)
        load_round(port, mamp, scene, work, "round 2")
        after = resident_kib(process.pid)
        check(process.poll() is None, f"mamp view died (exit {process.poll()})")
        growth = (after - before) / before
        print(f"memory (VmRSS): {before} KiB before, {middle} after round 1, {after} after "
              f"round 2: {100 * growth:+.1f} %", flush=True)
        if os.environ.get("MAMP_SANITIZED"):
            # ASan holds freed memory in its quarantine (up to 256 MB) on purpose: resident
            # memory there says nothing about leaks, which LeakSanitizer checks instead.
            print("memory bound not checked under ASan (scripts/sanitize-tests.sh)")
        else:
            check(growth <= 0.10, f"memory grew {100 * growth:.1f} % (> 10 %)")
    finally:
        process.terminate()
        try:
            process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
    print("the viewer answered every request and stayed within its memory")


if __name__ == "__main__":
    try:
        main(*sys.argv[1:3])
    except Failure as failure:
        print(f"FAILED: {failure}", file=sys.stderr)
        sys.exit(1)
