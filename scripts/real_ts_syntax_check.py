#!/usr/bin/env python3
"""Compiles (syntax only) every accuracy and perf test source of our modules against OpenCV's REAL opencv_ts
headers instead of our modules/ts, so a test that builds standalone is known to build inside OpenCV's tree.

It replays the build's own compile commands (compile_commands.json: same defines, include folders, standard),
swapping our modules/ts include folder for the real one from OpenCV's source (plus an empty cvconfig.h, the one
generated header the real ts.hpp includes; the installed OpenCV headers are the same 4.6 release).
    usage: real_ts_syntax_check.py BUILD_DIR OPENCV_SOURCE_DIR [JOBS]
Exit 0 when every file compiles, 1 when one does not (its first errors are printed), 2 on bad arguments."""
import json, os, re, shlex, subprocess, sys, tempfile
from concurrent.futures import ThreadPoolExecutor

def fail_usage(message):
    print('real_ts_syntax_check: ' + message, file=sys.stderr)
    sys.exit(2)

def test_commands(build, opencv_source, stub_dir):
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ours = '-I' + os.path.join(root, 'modules', 'ts', 'include')
    real = ['-I' + stub_dir, '-I' + os.path.join(opencv_source, 'modules', 'ts', 'include')]
    for entry in json.load(open(os.path.join(build, 'compile_commands.json'))):
        source = entry['file']
        if not re.search(r'/modules/(?!ts/)[^/]+/(test|perf)/[^/]+\.cpp$', source):
            continue
        args, command, skip = shlex.split(entry['command']), [], False
        if ours not in args:
            continue  # not a file that includes our ts (nothing to compare)
        for a in args:
            if skip:
                skip = False
            elif a == '-o':
                skip = True
            elif a == '-c':
                continue
            elif a == ours:
                command += real
            else:
                command.append(a)
        if command and 'ccache' in os.path.basename(command[0]):
            command = command[1:]
        yield source, command[:1] + ['-fsyntax-only'] + command[1:], entry['directory']

def compile_one(job):
    source, command, directory = job
    result = subprocess.run(command, cwd=directory, capture_output=True, text=True)
    errors = [line for line in result.stderr.splitlines() if 'error' in line][:6]
    return source, result.returncode, errors

def main():
    if len(sys.argv) not in (3, 4):
        fail_usage('usage: real_ts_syntax_check.py BUILD_DIR OPENCV_SOURCE_DIR [JOBS]')
    build, opencv_source = sys.argv[1], sys.argv[2]
    if len(sys.argv) == 4 and not (sys.argv[3].isdigit() and int(sys.argv[3]) >= 1):
        fail_usage('JOBS must be a positive integer, got ' + repr(sys.argv[3]))
    jobs = int(sys.argv[3]) if len(sys.argv) == 4 else os.cpu_count()
    if not os.path.isfile(os.path.join(build, 'compile_commands.json')):
        fail_usage(build + '/compile_commands.json not found (configure with CMAKE_EXPORT_COMPILE_COMMANDS=ON)')
    if not os.path.isfile(os.path.join(opencv_source, 'modules', 'ts', 'include', 'opencv2', 'ts.hpp')):
        fail_usage(opencv_source + ' is not an OpenCV source tree (no modules/ts/include/opencv2/ts.hpp)')
    with tempfile.TemporaryDirectory() as stub_dir:
        open(os.path.join(stub_dir, 'cvconfig.h'), 'w').close()
        work = list(test_commands(build, opencv_source, stub_dir))
        with ThreadPoolExecutor(jobs) as pool:
            results = list(pool.map(compile_one, work))
    failed = [r for r in results if r[1] != 0]
    for source, _, errors in failed:
        print('does not compile against the real opencv_ts: ' + source)
        print('\n'.join('    ' + e for e in errors))
    print('real_ts_syntax_check: %d test/perf sources, %d failed' % (len(results), len(failed)))
    sys.exit(1 if failed or not results else 0)

if __name__ == '__main__':
    main()
