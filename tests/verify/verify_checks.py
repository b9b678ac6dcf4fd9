"""Shared by the CLI verification scripts (test_studies, test_stability, test_accuracy): a check
that prints its result and counts failures, and the exit status from the count."""
import sys

failures = 0


def check(ok, what):
    """Prints 'ok' or 'FAIL' with what was checked; counts the failures."""
    global failures
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures += 1


def finish():
    """Prints the number of failures and exits with status 1 if there were any."""
    print(f"{failures} failure(s)")
    sys.exit(1 if failures else 0)
