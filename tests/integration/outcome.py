"""How the integration scripts end: one line counting what passed, then each
failure on its own line; the exit status is 1 if anything failed."""


def report(count, noun, passed_as, failures, failure_label):
    print(f"{count} {noun}, {count - len(failures)} {passed_as}")
    for f in failures:
        print(f"  {failure_label}:", f)
    return 1 if failures else 0
