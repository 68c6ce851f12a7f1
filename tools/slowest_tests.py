#!/usr/bin/env python3
"""The slowest tests of a ctest run, from its JUnit file (ctest --output-junit).

    tools/slowest_tests.py build/ci/ctest-junit.xml [N]

Prints the N (default 10) longest tests, longest first, with their seconds and
their share of the summed test time, so that CI's log says which tests to
shorten. Bad input: one message, exit 2.
"""
import sys
import xml.etree.ElementTree as ET


def main(argv):
    if len(argv) not in (2, 3) or (len(argv) == 3 and not argv[2].isdigit()):
        print("usage: slowest_tests.py JUNIT_XML [N]", file=sys.stderr)
        return 2
    count = int(argv[2]) if len(argv) == 3 else 10
    try:
        cases = ET.parse(argv[1]).getroot().iter("testcase")
        times = sorted(((float(c.get("time", "0")), c.get("name", "?")) for c in cases), reverse=True)
    except (OSError, ET.ParseError, ValueError) as e:
        print(f"slowest_tests.py: cannot read {argv[1]}: {e}", file=sys.stderr)
        return 2
    total = sum(t for t, _ in times) or 1.0
    print(f"the {min(count, len(times))} slowest of {len(times)} tests ({total:.0f} s summed):")
    for seconds, name in times[:count]:
        print(f"  {seconds:7.1f} s  {100 * seconds / total:4.1f}%  {name}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
