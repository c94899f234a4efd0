# Benchmarks print figures; they are scripts over the CLI (bench/run.sh), not ctest tests.
