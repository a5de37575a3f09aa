#!/usr/bin/env python3
"""Where a build's time went, from ninja's log: seconds per kind of step.

  .ci/ninja_times.py BUILD_DIR [--top N]

Reads BUILD_DIR/.ninja_log (the last run of every step: start and end in ms)
and prints, per kind (gift / sim library objects, gift command objects, test
objects split fast / not fast, links, generated objects), the number of steps
and the sum of their durations. Each step is one process on one core, so on an
otherwise idle machine the sum is the build's CPU time and sum / cores its wall
time when the cores stay busy; the busy line says how many seconds 0, 1, 2 or
more steps ran at once. --top N lists the N longest steps.
"""
import argparse
import collections
import os
import re

here = os.path.dirname(os.path.abspath(__file__))


def fast_programs():
    """Test programs labelled fast in tests/CMakeLists.txt (named as gift_test names them)."""
    names = set()
    with open(os.path.join(here, '..', 'tests', 'CMakeLists.txt')) as f:
        for line in f:
            m = re.match(r'\s*gift_test\((\S+?)\.cc\b(.*)\)', line)
            if m and re.search(r'\bLABELS\b[^)]*\bfast\b', m.group(2)):
                names.add(m.group(1).replace('/', '_'))
    return names


def kind(target, fast):
    m = re.match(r'tests/CMakeFiles/(\w+)\.dir/', target)
    if m:
        return 'test object (fast)' if m.group(1) in fast else 'test object (not fast)'
    m = re.match(r'tests/(\w+)$', target)
    if m:
        return 'test link (fast)' if m.group(1) in fast else 'test link (not fast)'
    if target.startswith('gift/CMakeFiles/gift.dir/'):
        return 'gift library objects'
    if target.startswith('sim/CMakeFiles/sim.dir/'):
        return 'sim library objects'
    if 'gift_cli.dir' in target:
        return 'gift command objects'
    if target.endswith('objects.txt'):
        return 'generated objects'
    return 'other (links of gift, libraries)'


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument('build_dir')
    p.add_argument('--top', type=int, default=0)
    a = p.parse_args()
    steps = {}
    with open(os.path.join(a.build_dir, '.ninja_log')) as f:
        for line in f:
            if line.startswith('#'):
                continue
            start, end, _, target, _ = line.rstrip('\n').split('\t')
            steps[target] = (int(start) / 1000.0, int(end) / 1000.0)  # the last run of each step
    # Outputs of one command (the objects custom command has two) count once.
    by_edge = {}
    for t, (s, e) in steps.items():
        by_edge.setdefault((s, e, os.path.basename(t)), t)
    fast = fast_programs()
    n, total = collections.Counter(), collections.Counter()
    for (s, e, _), t in by_edge.items():
        k = kind(t, fast)
        n[k] += 1
        total[k] += e - s
    for k in sorted(total, key=total.get, reverse=True):
        print(f'{k:34s} {n[k]:4d} steps {total[k]:8.1f} s')
    print(f'{"sum":34s} {sum(n.values()):4d} steps {sum(total.values()):8.1f} s')
    t0 = min(s for s, _, _ in by_edge)
    t1 = max(e for _, e, _ in by_edge)
    busy = collections.Counter()
    for sec in range(int(t0), int(t1) + 1):
        busy[min(3, sum(1 for s, e, _ in by_edge if s <= sec + 0.5 < e))] += 1
    print(f'span {t1 - t0:.0f} s; seconds with 0/1/2/3+ steps running: '
          f'{busy[0]}/{busy[1]}/{busy[2]}/{busy[3]}')
    if a.top:
        for (s, e, _), t in sorted(by_edge.items(), key=lambda x: x[0][0] - x[0][1])[:a.top]:
            print(f'{e - s:7.1f} s  {t}')


if __name__ == '__main__':
    main()
