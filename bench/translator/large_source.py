#!/usr/bin/env python3
"""msspc's time on a large generated source against clang's own parse of it.

Writes a program of N file-local helpers and B annotated loops (about 120 bytes a helper:
N = 45000 is 5.5 MB), then times `clang++ -fsyntax-only` and `msspc` on it, each REPEAT times
interleaved, and prints the medians and their ratio (issue 14: within 3 times clang's).
  bench/translator/large_source.py BUILD_DIR [--helpers N] [--loops B] [--repeat R]
"""
import argparse
import pathlib
import statistics
import subprocess
import tempfile
import time


def write_program(path, helpers, loops):
    lines = ['#include <vector>', '#pragma mssp state',
             'struct S { int n = 0; std::vector<double> v; double total = 0; };']
    for k in range(helpers):
        lines.append(f'static double helper_{k}(double x) {{ double y = x * {k % 7 + 1}.0; '
                     f'for (int i = 0; i < 3; ++i) y += 0.5 * i; return y - {k}.0; }}')
    lines += ['#pragma mssp program', 'void run(S& s) {']
    for b in range(loops):
        lines.append(f'#pragma mssp parallel_for loop{b} reduce(+: total)')
        lines.append(f'  for (int i = 0; i < s.n; ++i) s.total += helper_{b % helpers}(s.v[i]);')
    lines += ['}', 'int main() { S s; run(s); }']
    path.write_text('\n'.join(lines) + '\n')


def seconds(command):
    started = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - started


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('build')
    parser.add_argument('--helpers', type=int, default=45000)
    parser.add_argument('--loops', type=int, default=200)
    parser.add_argument('--repeat', type=int, default=3)
    args = parser.parse_args()
    msspc = pathlib.Path(args.build, 'bin', 'msspc').resolve()
    with tempfile.TemporaryDirectory() as work:
        source = pathlib.Path(work, 'large.cpp')
        write_program(source, args.helpers, args.loops)
        out = pathlib.Path(work, 'out')
        out.mkdir()
        clang, ours = [], []
        for _ in range(args.repeat):
            clang.append(seconds(['clang++', '-std=c++17', '-fsyntax-only', str(source)]))
            ours.append(seconds([str(msspc), str(source), '-o', str(out), '--', '-std=c++17']))
        size = source.stat().st_size / 1e6
        c, m = statistics.median(clang), statistics.median(ours)
        print(f'{size:.1f} MB, {args.helpers} helpers, {args.loops} loops: clang -fsyntax-only {c:.2f} s, '
              f'msspc {m:.2f} s, ratio {m / c:.2f} (medians of {args.repeat})')


if __name__ == '__main__':
    main()
