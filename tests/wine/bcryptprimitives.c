/* A stand-in for Windows' bcryptprimitives.dll, for the Wine prefix of the tests
 * only (scripts/wine.sh builds it into the prefix; it is never packaged in an FMU).
 *
 * Why: Rust's standard library (1.78 and later) imports ProcessPrng from
 * bcryptprimitives.dll, which every Windows 10 and later has, but Wine 8.0 (Debian 12)
 * does not. Without it the DLL does not load under Wine at all.
 *
 * ProcessPrng(buffer, length) fills the buffer with random bytes and always returns
 * TRUE (documented: "always returns TRUE"). Here the bytes come from RtlGenRandom
 * (advapi32's SystemFunction036), which Wine implements. */
#include <windows.h>

BOOLEAN WINAPI SystemFunction036(PVOID buffer, ULONG length);

BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length)
{
    while (length > 0) {
        ULONG chunk = length > 0x40000000 ? 0x40000000 : (ULONG)length;
        if (!SystemFunction036(data, chunk))
            return FALSE;
        data += chunk;
        length -= chunk;
    }
    return TRUE;
}
