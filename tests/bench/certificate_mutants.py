#!/usr/bin/env python3
# Differential mutants of an optimality certificate (docs/verification.md, session 7): random one-line mutants of a
# version-1 certificate (a g lowered, a state moved in or out of C, another parent, a value changed, the claim
# raised, or C changed with a g raised), each checked by two auvplan binaries (e.g. main's and a branch's checker).
# Prints every mutant whose verdict or exit code differs, then the counts; a checker change that weakens soundness
# shows as new_accepts_old_rejects > 0.
#   auvplan solve D P --optimal --heuristic blind --certificate c.txt --certificate-text
#   tests/bench/certificate_mutants.py OLD/auvplan NEW/auvplan D P c.txt COUNT SEED
import os, random, subprocess, sys, tempfile
old_bin, new_bin, dom, prob, cert, n, seed = sys.argv[1:8]
lines = open(cert).read().split("\n")
first = next(i for i, l in enumerate(lines) if l.startswith("states ")) + 1
count = int(lines[first - 1].split()[1])
claim = next(i for i, l in enumerate(lines) if l.startswith("claim "))
rnd = random.Random(int(seed))
tmp = tempfile.mkdtemp()
def verdict(b, path):
    r = subprocess.run([b, "verify", dom, prob, "--check-certificate", path], capture_output=True, text=True)
    out = r.stdout + r.stderr
    kind = "certified" if ": certified" in out else "rejected" if ": rejected" in out else "unsupported" if "unsupported" in out else "other"
    return r.returncode, kind
stats = {"agree": 0, "disagree": 0, "certified": 0, "rejected": 0, "new_accepts_old_rejects": 0}
for k in range(int(n)):
    m = list(lines)
    i = first + rnd.randrange(1, count)
    f = m[i].split(" ")
    kind = k % 6
    if kind == 0: f[3] = repr(float(f[3]) - rnd.choice([1e-3, 0.5, 5.0]))            # g lowered
    elif kind == 1: f[2] = "r" if f[2] == "e" else "e"                                 # in / out of C
    elif kind == 2: f[1] = str(rnd.randrange(0, int(f[0])))                            # another parent
    elif kind == 3:                                                                    # a value changed
        v = 4 + rnd.randrange(0, 3)
        f[v] = repr(float(f[v]) + rnd.choice([1e-3, 1.0])) if f[v] != "undefined" else "0"
    elif kind == 4:                                                                    # a claim above the optimum
        b = m[claim].split(" ")
        if b[1] == "optimal":
            num, _, den = b[2].partition("/")
            b[2] = f"{int(num) + rnd.randrange(1, 50)}/{den}" if den else repr(float(num) + rnd.choice([0.01, 1.0]))
        m[claim] = " ".join(b)
    else:                                                                              # both: C changed and claim raised
        f[2] = "r" if f[2] == "e" else "e"
        f[3] = repr(float(f[3]) + 1.0)
    m[i] = " ".join(f)
    path = tmp + "/mutant.cert"
    open(path, "w").write("\n".join(m))
    a, b = verdict(old_bin, path), verdict(new_bin, path)
    stats["agree" if a == b else "disagree"] += 1
    stats[b[1]] = stats.get(b[1], 0) + 1
    if b[1] == "certified" and a[1] != "certified": stats["new_accepts_old_rejects"] += 1
    if a != b: print("DISAGREE", k, kind, a, b, m[i][:120], flush=True)
print(stats)
os.remove(tmp + "/mutant.cert") if os.path.exists(tmp + "/mutant.cert") else None
os.rmdir(tmp)
