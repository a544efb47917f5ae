# Runtime options of the sanitizer builds (scripts/test-sanitizers.sh, scripts/fuzz.sh), sourced
# by both. Any finding stops the process with an error exit, so a test fails on it:
#   ASan: halt on the first error; an allocation above 2 GiB returns null as malloc does on a
#         machine without that memory (third-party C code checks for it: ecCodes mallocs the
#         length a GRIB message claims, up to 2^64 bytes, before reading it; operator new throws
#         std::bad_alloc, which the fuzz targets count as a finding); leaks checked at exit (LeakSanitizer), with the suppressions of
#         lsan.supp (third-party libraries only); the process exits 1 when a leak remains.
#   UBSan: the code is built with -fno-sanitize-recover=all, and halt_on_error=1 makes sure of
#         it at run time; a stack trace with each report.
_vertisim_sanitizers_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:check_initialization_order=1:allocator_may_return_null=1:max_allocation_size_mb=2048${ASAN_EXTRA_OPTIONS:+:$ASAN_EXTRA_OPTIONS}"
export LSAN_OPTIONS="suppressions=$_vertisim_sanitizers_dir/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:report_error_type=1"
unset _vertisim_sanitizers_dir
