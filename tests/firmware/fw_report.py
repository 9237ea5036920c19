#!/usr/bin/env python3
"""fw_report.py: the firmware example's link checks, memory table and costs.

  python3 tests/firmware/fw_report.py --build build/fw --qemu OUT.txt \
          --doc docs/firmware.md (--check | --write)

From the cross build in --build (tests/firmware/CMakeLists.txt):
  * link map: no malloc/free/printf family and no _sbrk anywhere in fw.elf
    (nm) nor among the archive members the map says were pulled in;
  * call graph: every `bl`/tail `b` between functions in `objdump -d
    fw.elf`; indirect calls (`blx rN`) are listed and refused inside the
    core;
  * stack: per function from the .su files of -fstack-usage (our code) or,
    for library functions (libm, libgcc), from their prologue in the
    disassembly (push, vpush, sub sp); worst case along the call graph from
    each entry point (recursion is refused);
  * soft-double routines (__aeabi_d*, f2d, double libm) reachable from
    bn_nav_step, with their measured cost (the QEMU `D` lines);
  * per module (src/*.c): flash linked into fw.elf (text + rodata input
    sections from the map), flash of the whole object, RAM (data + bss,
    must be 0: no mutable globals), and the instance structs (nm -S of
    fw_sizes.c.obj);
  * costs from the QEMU run (`C` lines): instructions per call, per second
    of the 400 Hz pipeline and the fraction of a 168 MHz core.
--write replaces the block between the fw-report markers of --doc;
--check compares with the committed block and fails if a module's flash or
RAM grew by more than 10 % (or a row is new) without the table updated.
"""
import argparse
import glob
import os
import re
import subprocess
import sys

BEGIN = "<!-- fw-report:begin (tests/firmware/fw_report.py --write; do not edit) -->"
END = "<!-- fw-report:end -->"
FORBIDDEN = {"malloc", "_malloc_r", "free", "_free_r", "calloc", "_calloc_r", "realloc",
             "_realloc_r", "printf", "_printf_r", "vprintf", "vfprintf", "_vfprintf_r",
             "sprintf", "_sprintf_r", "snprintf", "_snprintf_r", "iprintf", "_vfiprintf_r",
             "puts", "_puts_r", "fputs", "fwrite", "_sbrk", "sbrk", "_sbrk_r"}
ENTRIES = ["bn_nav_step", "bn_nav_aid_height", "bn_nav_aid_axial_speed", "bn_nav_aid_borehole", "bn_nav_get_solution", "bn_nav_init",
           "bn_survey_angles_from_dcm", "bn_checkpoint_save", "bn_checkpoint_restore"]
DOUBLE_RE = re.compile(r"^(__aeabi_d\w+|__aeabi_f2d|__aeabi_[il]2d|__aeabi_ul2d|__aeabi_ui2d|"
                       r"sin|cos|tan|sqrt|atan2|atan|asin|acos|exp|log|fmod|floor|"
                       r"__ieee754_\w+(?<!f)|__kernel_(sin|cos|tan|rem_pio2))$")
GROWTH = 1.10
# indirect calls the core is allowed on the per-sample path, with the reason
INDIRECT_OK = {"bn_ekf_predict": "the optional prediction hook bn_ekf.hook (NULL unless a "
                                 "caller sets it; the host's smoother does): not followed, its "
                                 "stack is the hook's owner's"}


def run(*cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def fail(msg):
    print("FAIL " + msg)
    return 1


def parse_objdump(elf):
    """functions -> (callees, indirect call count, prologue stack bytes)"""
    funcs = {}
    cur = None
    head = 0
    hdr = re.compile(r"^([0-9a-f]+) <([^>]+)>:$")
    call = re.compile(r"\t(bl|b|b\.w|b[a-z]{2}|b[a-z]{2}\.w)\s+[0-9a-f]+ <([^>+]+)>")
    for line in run("arm-none-eabi-objdump", "-d", "--no-show-raw-insn", elf).splitlines():
        m = hdr.match(line)
        if m:
            cur = m.group(2)
            funcs[cur] = {"callees": set(), "indirect": 0, "prologue": 0, "sites": {}}
            head = 0
            continue
        if cur is None or not line.strip():
            continue
        f = funcs[cur]
        m = call.search(line)
        if m and m.group(2) != cur:
            f["callees"].add(m.group(2))
            f["sites"][m.group(2)] = f["sites"].get(m.group(2), 0) + 1
        if re.search(r"\tblx\s+r\d+", line):
            f["indirect"] += 1
        head += 1
        if head <= 12:  # the prologue
            m = re.search(r"\t(push|stmdb)(\.w)?\s+(sp!,\s*)?\{([^}]*)\}", line)
            if m:
                f["prologue"] += 4 * count_regs(m.group(4))
            m = re.search(r"\tvpush\s+\{([^}]*)\}", line)
            if m:
                f["prologue"] += count_vregs(m.group(1))
            m = re.search(r"\tsub(\.w|w)?\s+sp,\s*(sp,\s*)?#(\d+)", line)
            if m:
                f["prologue"] += int(m.group(3))
    return funcs


def count_regs(s):
    n = 0
    for part in s.split(","):
        part = part.strip()
        m = re.match(r"r(\d+)-r(\d+)", part)
        n += int(m.group(2)) - int(m.group(1)) + 1 if m else 1
    return n


def count_vregs(s):
    n = 0
    for part in s.split(","):
        part = part.strip()
        m = re.match(r"([sd])(\d+)-[sd](\d+)", part)
        if m:
            n += (int(m.group(3)) - int(m.group(2)) + 1) * (8 if m.group(1) == "d" else 4)
        else:
            n += 8 if part.startswith("d") else 4
    return n


def parse_su(build):
    su = {}
    for path in glob.glob(os.path.join(build, "**", "*.su"), recursive=True):
        for line in open(path):
            parts = line.rstrip("\n").split("\t")
            if len(parts) < 3:
                continue
            name = parts[0].rsplit(":", 1)[-1]
            su[name] = (max(int(parts[1]), su.get(name, (0, ""))[0]), parts[2])
    return su


def merge_ci(build, funcs):
    """add the compiler's call edges (-fcallgraph-info=su .ci files) to the
    objdump graph; returns (edges in .ci, edges only there)"""
    n = added = 0
    edge = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
    for path in glob.glob(os.path.join(build, "**", "*.ci"), recursive=True):
        for line in open(path):
            m = edge.search(line)
            if not m:
                continue
            src, dst = m.group(1).rsplit(":", 1)[-1], m.group(2).rsplit(":", 1)[-1]
            if src not in funcs:
                continue  # inlined everywhere or not linked
            n += 1
            if dst not in funcs[src]["callees"] and dst in funcs:
                funcs[src]["callees"].add(dst)
                added += 1
    return n, added


def worst_stack(funcs, su, entry):
    memo, chain = {}, {}

    def frame(f):
        if f in su:
            return su[f][0], "su"
        return funcs.get(f, {}).get("prologue", 0), "prologue"

    def depth(f, stack):
        if f in stack:
            raise RuntimeError("recursion: " + " -> ".join(stack + [f]))
        if f in memo:
            return memo[f]
        own, _ = frame(f)
        best, best_c = 0, None
        for c in sorted(funcs.get(f, {}).get("callees", ())):
            d = depth(c, stack + [f])
            if d > best:
                best, best_c = d, c
        memo[f] = own + best
        chain[f] = best_c
        return memo[f]

    total = depth(entry, [])
    path, f = [], entry
    while f:
        path.append(f)
        f = chain.get(f)
    return total, path


def reachable(funcs, entry):
    seen, todo = set(), [entry]
    while todo:
        f = todo.pop()
        if f in seen:
            continue
        seen.add(f)
        todo.extend(funcs.get(f, {}).get("callees", ()))
    return seen


def map_flash(mapfile):
    """linked text+rodata bytes per core object (and for the newlib-nano and
    libgcc members together), from the map's input sections"""
    sizes = {}
    text = open(mapfile).read()
    # only what was linked: skip the "Discarded input sections" part
    lines = text[text.index("Linker script and memory map"):].splitlines()

    def owner(path):
        m = re.search(r"libborenav_m4f\.a\((\w+)\.c\.obj\)", path)
        if m:
            return m.group(1)
        if re.search(r"/lib(m|gcc|c_nano|c)\.a\(", path):
            return "(libm, libgcc, libc)"
        return None

    sec = None
    for line in lines:
        m = re.match(r"^ (\.(text|rodata)\S*)(\s+0x[0-9a-f]+\s+0x([0-9a-f]+)\s+(\S+))?", line)
        if m:
            sec = m.group(1)
            if m.group(3):
                o = owner(m.group(5))
                if o:
                    sizes[o] = sizes.get(o, 0) + int(m.group(4), 16)
                sec = None
            continue
        if sec:
            mm = re.match(r"^\s+0x[0-9a-f]+\s+0x([0-9a-f]+)\s+(\S+)", line)
            if mm:
                o = owner(mm.group(2))
                if o:
                    sizes[o] = sizes.get(o, 0) + int(mm.group(1), 16)
            sec = None
    return sizes


def object_sizes(build):
    """(text+rodata, data+bss) of each core object, whole object"""
    out = {}
    for obj in glob.glob(os.path.join(build, "CMakeFiles", "borenav_m4f.dir", "**", "*.c.obj"),
                         recursive=True):
        mod = os.path.basename(obj)[:-len(".c.obj")]
        flash = ram = 0
        for line in run("arm-none-eabi-size", "-A", obj).splitlines():
            p = line.split()
            if len(p) < 2 or not p[1].isdigit():
                continue
            if p[0].startswith((".text", ".rodata")):
                flash += int(p[1])
            elif p[0].startswith((".data", ".bss")):
                ram += int(p[1])
        out[mod] = (flash, ram)
    return out


def struct_sizes(build):
    objs = glob.glob(os.path.join(build, "CMakeFiles", "fw_sizes.dir", "**", "*.obj"),
                     recursive=True)
    sizes = {}
    for line in run("arm-none-eabi-nm", "-S", objs[0]).splitlines():
        p = line.split()
        if len(p) == 4 and p[3].startswith("fw_sizeof_"):
            sizes[p[3][len("fw_sizeof_"):]] = int(p[1], 16)
    return sizes


def qemu_lines(path):
    cost, dcost, misc = {}, {}, {}
    for line in open(path):
        p = line.split()
        if not p:
            continue
        if p[0] == "C" and len(p) == 6:
            cost[p[1]] = tuple(int(x) for x in p[2:])
        elif p[0] == "D" and len(p) == 3:
            dcost[p[1]] = int(p[2])
        elif p[0] in ("K", "O", "H", "N", "X"):
            misc[p[0]] = p[1:]
    return cost, dcost, misc


def table_rows(text):
    """module -> (flash linked, RAM) from a committed table"""
    rows = {}
    inside = False
    for line in text.splitlines():
        if line.startswith(BEGIN):
            inside = True
        elif line.startswith(END):
            inside = False
        elif inside and line.startswith("| `"):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            try:
                if len(cells) == 5:    # module: flash linked, RAM
                    rows[cells[0].strip("`")] = (int(cells[1]), int(cells[3]))
                elif len(cells) == 2:  # instance struct: its size is RAM
                    rows["struct " + cells[0].strip("`")] = (0, int(cells[1]))
            except ValueError:
                pass
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True)
    ap.add_argument("--qemu", required=True)
    ap.add_argument("--doc", required=True)
    ap.add_argument("--write", action="store_true")
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args()
    elf = os.path.join(a.build, "fw.elf")
    mapfile = os.path.join(a.build, "fw.map")
    bad = 0

    # ---- link checks
    syms = set()
    for line in run("arm-none-eabi-nm", elf).splitlines():
        p = line.split()
        if len(p) >= 2:
            syms.add(p[-1])
    hit = sorted(syms & FORBIDDEN)
    maptext = open(mapfile).read()
    members = re.findall(r"^\S*\(([^)]+)\)", maptext.split("Allocating common symbols")[0]
                         .split("Discarded input sections")[0], re.M)
    badmem = sorted({m for m in members if re.search(r"malloc|printf|sbrk|fwrite|puts", m)})
    if hit or badmem:
        bad += fail("heap or printf in fw.elf: %s %s" % (hit, badmem))
    else:
        print("ok   no malloc/free/printf/puts/_sbrk in fw.elf (nm) nor among the %d archive "
              "members the map pulled in" % len(members))

    funcs = parse_objdump(elf)
    n_ci, n_added = merge_ci(a.build, funcs)
    print("ok   call graph: %d call edges from objdump -d fw.elf, %d from -fcallgraph-info "
          "call sites (%d edges among them not seen in the disassembly, added)"
          % (sum(len(f["callees"]) for f in funcs.values()) - n_added, n_ci, n_added))
    su = parse_su(a.build)
    core_mod = {}
    for path in glob.glob(os.path.join(a.build, "CMakeFiles", "borenav_m4f.dir", "**", "*.su"),
                          recursive=True):
        mod = os.path.basename(path)[:-len(".c.su")]
        for line in open(path):
            core_mod[line.split("\t")[0].rsplit(":", 1)[-1]] = mod
            if "dynamic" in line.split("\t")[-1]:
                bad += fail("dynamic stack in the core: " + line.strip())
    for f in sorted(set().union(*(reachable(funcs, e) for e in ENTRIES[:4]))):
        if funcs.get(f, {}).get("indirect"):
            if f in INDIRECT_OK:
                print("note indirect call in %s: %s" % (f, INDIRECT_OK[f]))
            else:
                bad += fail("indirect call in %s on the per-sample path" % f)

    # ---- soft double on the per-sample path
    cost, dcost, misc = qemu_lines(a.qemu)
    per_sample = reachable(funcs, "bn_nav_step")
    dbl = sorted(f for f in per_sample if DOUBLE_RE.match(f))
    callers = {d: sorted("%s (%d call sites)" % (f, funcs[f]["sites"].get(d, 0))
                         for f in per_sample if d in funcs.get(f, {}).get("callees", ())
                         and not DOUBLE_RE.match(f)) for d in dbl}

    # ---- stack
    stacks = []
    for e in ENTRIES:
        if e not in funcs:
            continue
        try:
            d, path = worst_stack(funcs, su, e)
        except RuntimeError as ex:
            bad += fail(str(ex))
            continue
        stacks.append((e, d, path))

    # worst stack of any linked function of each module, called from outside
    mod_stack = {}
    for f, mod in core_mod.items():
        if f in funcs:
            try:
                d, _ = worst_stack(funcs, su, f)
            except RuntimeError:
                continue
            mod_stack[mod] = max(mod_stack.get(mod, 0), d)

    # ---- sizes
    linked = map_flash(mapfile)
    whole = object_sizes(a.build)
    structs = struct_sizes(a.build)
    for mod, (fl, ram) in sorted(whole.items()):
        if ram:
            bad += fail("module %s has %d bytes of data/bss (the core has no mutable globals)"
                        % (mod, ram))

    # ---- the table
    out = [BEGIN, "",
           "Cortex-M4F, arm-none-eabi-gcc %s, `-O2 -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 "
           "-mfloat-abi=hard -ffunction-sections -fdata-sections`, float core, linked with "
           "`--gc-sections` into the example `fw.elf` (tests/firmware)."
           % run("arm-none-eabi-gcc", "-dumpversion").strip(), "",
           "| module | flash linked (B) | flash whole object (B) | RAM data+bss (B) | "
           "worst stack of a call into it (B) |",
           "|---|---|---|---|---|"]
    for mod in sorted(whole):
        out.append("| `%s` | %d | %d | %d | %s |" % (mod, linked.get(mod, 0), whole[mod][0],
                                                  whole[mod][1], mod_stack.get(mod, "-")))
    out.append("| `total` | %d | %d | %d | %d |" % (
        sum(v for k, v in linked.items() if k in whole), sum(v[0] for v in whole.values()),
        sum(v[1] for v in whole.values()), max(mod_stack.values() or [0])))
    libs = "(libm, libgcc, libc)"
    out.append("| `%s` | %d | - | - | - |" % (libs, linked.get(libs, 0)))
    out += ["", "Instances (caller-owned RAM, `sizeof` on the target):", "",
            "| struct | bytes |", "|---|---|"]
    for k in sorted(structs):
        out.append("| `%s` | %d |" % (k, structs[k]))
    out += ["", "Worst-case stack from each entry point (frames from `-fstack-usage`; library "
            "functions from their prologue), and the deepest chain:", "",
            "| entry point | stack (B) | deepest chain |", "|---|---|---|"]
    for e, d, path in stacks:
        out.append("| `%s` | %d | %s |" % (e, d, " > ".join(path)))
    if "H" in misc:
        out += ["", "Measured stack high-water mark of the whole example run (painted stack, "
                "main and everything below it): %s bytes." % misc["H"][0]]
    out += ["", "Soft-double routines reachable from `bn_nav_step` (the M4F FPU is single "
            "precision), with their cost measured under QEMU (instructions per call, loop "
            "difference):", "", "| routine | called from | instructions per call |", "|---|---|---|"]
    for d in dbl:
        out.append("| `%s` | %s | %s |" % (d, ", ".join(callers[d]) or "-",
                                          dcost.get(d, "not measured")))
    if not dbl:
        out.append("| none | | |")
    if "bn_earth_local_eval" in dcost:
        out += ["", "`bn_earth_local_eval` (called twice per sample: mechanization and the "
                "filter's interval sums) measured %d instructions per call, its `__aeabi_d2f` "
                "call sites included." % dcost["bn_earth_local_eval"]]
    out += ["", "Cost per call under QEMU (`-icount shift=0`: instructions; SysTick at 40 "
            "instructions per tick: a 200000-instruction calibration loop measured %s ticks, "
            "5000 expected; an empty timed interval %s instructions):"
            % (misc.get("K", ["", "?"])[1], misc.get("O", ["?"])[0]), "",
            "| call | calls | mean | min | max |", "|---|---|---|---|---|"]
    total_insn = 0
    for name, (calls, total, mn, mx) in cost.items():
        if calls:
            out.append("| `%s` | %d | %d | %d | %d |" % (name, calls, total // calls, mn, mx))
        if name.startswith("bn_nav_step") or name.startswith("bn_nav_aid_"):
            total_insn += total
    nsamp = int(misc.get("N", ["0"])[0])
    if nsamp:
        seconds = nsamp / 400.0
        ips = total_insn / seconds
        out += ["", "The 400 Hz pipeline (every `bn_nav_step` plus the 10 Hz aids `bn_nav_aid_height`, "
                "`bn_nav_aid_axial_speed`, `bn_nav_aid_borehole`) "
                "over the log: %d instructions in %.1f s of data = %.0f instructions per sample, "
                "%.2f M instructions/s; on a 168 MHz Cortex-M4F at CPI 1.0 / 1.25 / 1.5: "
                "**%.2f %% / %.2f %% / %.2f %%** of the core." % (
                    total_insn, seconds, total_insn / nsamp, ips / 1e6, 100 * ips / 168e6,
                    125 * ips / 168e6, 150 * ips / 168e6)]
        c = dict(cost)
        aids = ("bn_nav_aid_height", "bn_nav_aid_axial_speed", "bn_nav_aid_borehole")
        if all(k in c and c[k][0] for k in ("bn_nav_step(plain)", "bn_nav_step(predict+zupt+zaru)")
               + aids):
            worst = 39 * c["bn_nav_step(plain)"][3] + c["bn_nav_step(predict+zupt+zaru)"][3] + \
                sum(c[k][3] for k in aids)
            out.append("Worst 100 ms (39 plain steps at their max, one prediction with ZUPT and "
                       "ZARU at its max, the three aids at their max): %d instructions = %.2f %% "
                       "of 100 ms at 168 MHz and CPI 1.5." % (worst, 100 * 1.5 * worst / 16.8e6))
    out += ["", END]
    table = "\n".join(out)
    os.makedirs(a.build, exist_ok=True)
    with open(os.path.join(a.build, "fw_report.md"), "w") as f:
        f.write(table + "\n")
    print(table)

    # ---- compare with / write the committed table
    doc = open(a.doc).read() if os.path.exists(a.doc) else ""
    if a.check:
        old = table_rows(doc)
        new = table_rows(table)
        if not old:
            bad += fail("%s has no fw-report table: run with --write" % a.doc)
        for mod, (fl, ram) in new.items():
            if mod not in old:
                bad += fail("module %s is not in the committed table of %s: run --write" % (mod, a.doc))
                continue
            ofl, oram = old[mod]
            for what, o, n in (("flash", ofl, fl), ("RAM", oram, ram)):
                if n > o * GROWTH and n - o > 16:
                    bad += fail("%s of %s grew from %d to %d bytes (> 10 %%) without the table "
                                "in %s updated (run fw_report.py --write)" % (what, mod, o, n, a.doc))
        if not bad:
            print("ok   flash and RAM per module within 10 % of the committed table in " + a.doc)
    if a.write:
        if BEGIN in doc and END in doc:
            doc = doc[:doc.index(BEGIN)] + table + doc[doc.index(END) + len(END):]
        else:
            doc += "\n" + table + "\n"
        with open(a.doc, "w") as f:
            f.write(doc)
        print("wrote the table into " + a.doc)
    print("fw_report: %d problem(s)" % bad)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
