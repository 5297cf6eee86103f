"""A deliberately misbehaving implementation for the runner's tests.

Each call's args say what to do: `{"reply": V}` answers V; `{"behave": "crash"}` exits
mid-session; "hang", "garbage", "flood", "out_of_order", "skip", "huge_line", "stderr",
"error", "bad_code", "unsupported", "not_json_reply" misbehave as named. Command-line
flags misbehave at start: --ops A,B (hello lists only these), --no-hello, --bad-hello,
--print-before-hello, --no-read (never reads a call), --hang-at N (hangs at the Nth call of
every session).
"""

import json
import os
import sys
import time

args = sys.argv[1:]
ops = None
if "--ops" in args:
    ops = args[args.index("--ops") + 1].split(",")


def send(msg):
    sys.stdout.write(json.dumps(msg) + "\n")
    sys.stdout.flush()


def main():
    hang_at = int(args[args.index("--hang-at") + 1]) if "--hang-at" in args else 0
    calls = 0
    for line in sys.stdin:
        msg = json.loads(line)
        if msg["type"] == "hello":
            if "--no-hello" in args:
                sys.exit(1)
            if "--print-before-hello" in args:
                print("starting up, hello world")
            if "--bad-hello" in args:
                send({"type": "hello", "protocol": 99, "ops": []})
                continue
            send({"type": "hello", "protocol": 1, "name": "fake", "language": "python", "version": "0",
                  "ops": ops if ops is not None else ["clip.lb_rule", "clip.outcode", "clip.lb_pq"]})
            if "--no-read" in args:
                time.sleep(3600)
            continue
        if msg["type"] == "bye":
            return
        cid, a = msg["id"], msg["args"]
        calls += 1
        if calls == hang_at:
            time.sleep(3600)
        behave = a.get("behave")
        if behave == "crash":
            sys.stdout.flush()
            os._exit(3)
        if behave == "traceback":
            time.sleep(0.05)  # some work before failing, as a real program does
            sys.stderr.write("Traceback (most recent call last):\nZeroDivisionError: division by zero\n")
            sys.stderr.flush()
            os._exit(1)
        if behave == "segv":
            os.kill(os.getpid(), 11)
        if behave == "hang":
            time.sleep(3600)
        if behave == "garbage":
            print("debug: computing the answer")
            print("{not json")
            print(json.dumps({"type": "note", "text": "a JSON object that is not a protocol message"}))
        if behave == "flood":
            chunk = "x" * 1000 + "\n"
            while True:
                sys.stdout.write(chunk)
        if behave == "huge_line":
            chunk = "y" * 65536
            while True:
                sys.stdout.write(chunk)
        if behave == "stderr":
            print("warning: about to answer", file=sys.stderr, flush=True)
        if behave == "out_of_order":
            send({"type": "result", "id": cid + 1000, "value": a.get("reply")})
            continue
        if behave == "skip":
            continue
        if behave == "error":
            send({"type": "error", "id": cid, "code": a["code"], "message": "as asked"})
            continue
        if behave == "bad_code":
            send({"type": "error", "id": cid, "code": "oops", "message": "not a code"})
            continue
        if behave == "unsupported":
            send({"type": "unsupported", "id": cid})
            continue
        if behave == "no_value":
            send({"type": "result", "id": cid})
            continue
        send({"type": "result", "id": cid, "value": a.get("reply")})


main()
