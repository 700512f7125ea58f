"""The binaries of every packaged FMU, on every platform, read as an importer's
loader would: no tool of the build is asked, the files are parsed here.

- linux64 (ELF): the manylinux2014 policy, as auditwheel applies it — no symbol
  version newer than GLIBC_2.17 (GCC_4.8.0 for libgcc_s), NEEDED only libc, libm,
  libdl, libpthread, librt, libgcc_s and the dynamic loader; exports exactly the
  44 fmi2 and 75 fmi3 functions; stripped (no .symtab, no debug sections).
- win64 (PE): an AMD64 DLL that exports the 44 fmi2 and 75 fmi3 functions
  undecorated and nothing else, and imports only DLLs every Windows 10+ has (no MinGW runtime DLL).
- darwin64 (Mach-O): a universal binary with x86_64 and arm64 slices (FMI 2.0's
  ``darwin64``; FMI 3.0's ``x86_64-darwin`` and ``aarch64-darwin`` each hold the thin
  slice of its architecture, byte for byte the slice of the universal one), each a
  dylib exporting the 119 (as `_fmi2…`, `_fmi3…`) and linked only against /usr/lib/libSystem
  and libiconv (with libcharset, its companion in /usr/lib). Zig's Mach-O linker
  ignores rustc's exported-symbols list, so each slice also exports ~2,700
  Rust-mangled symbols and five runtime ones: checked to be exactly that, nothing
  else (no C-named symbol an importer could mistake). Built and checked here, not run.

Which platforms every FMU must carry: ``HELI_PLATFORMS`` (space separated),
default all three, what ``scripts/release.sh`` packages (scripts/test.sh runs
it before pytest). The FMUs are those of ``target/fmu/`` (FMI 2.0 platform
folders), of ``target/fmu/fmi3/`` (FMI 3.0 platform tuples: ``x86_64-linux``,
``x86_64-windows``, ``x86_64-darwin`` and ``aarch64-darwin``, the last two thin
slices of the universal dylib) and those inside ``HelicopterSystem.ssp``.
"""

from __future__ import annotations

import functools
import io
import os
import re
import struct
import zipfile

import pytest

from conftest import EVERY_FMU, FMI3_ONLY, REPO
from test_fmu_validate import FMI_FUNCTIONS

FMU_DIR = REPO / "target" / "fmu"
SSP = FMU_DIR / "HelicopterSystem.ssp"
PLATFORMS = os.environ.get("HELI_PLATFORMS", "linux64 win64 darwin64").split()
SUFFIX = {"linux64": "so", "win64": "dll", "darwin64": "dylib"}
RELEASE_HINT = "scripts/release.sh packages every platform (HELI_PLATFORMS names the ones expected)"

# manylinux2014 (PEP 599): the libraries an importer's system is assumed to have,
# and the newest symbol version of each versioned library.
MANYLINUX2014_LIBS = {"libc.so.6", "libm.so.6", "libdl.so.2", "libpthread.so.0", "librt.so.1",
                      "libgcc_s.so.1", "ld-linux-x86-64.so.2"}
MANYLINUX2014_MAX = {"GLIBC": (2, 17), "GCC": (4, 8, 0)}

# DLLs of Windows itself (System32) that the Rust standard library and mingw-w64's
# static runtime import. msvcrt.dll ships with every Windows; bcryptprimitives.dll
# (ProcessPrng) with Windows 10 and later; api-ms-win-core-synch-l1-2-0.dll
# (WaitOnAddress) is an API set of Windows 8 and later.
WINDOWS_SYSTEM_DLLS = {"kernel32.dll", "ntdll.dll", "msvcrt.dll", "bcrypt.dll", "bcryptprimitives.dll",
                       "advapi32.dll", "ws2_32.dll", "userenv.dll", "api-ms-win-core-synch-l1-2-0.dll"}

# libcharset.1.dylib is libiconv's own companion library, in /usr/lib of every macOS;
# Zig records it beside libiconv (which Rust's standard library links on Apple targets).
DARWIN_DYLIBS = {"/usr/lib/libSystem.B.dylib", "/usr/lib/libiconv.2.dylib", "/usr/lib/libcharset.1.dylib"}
# What Zig's linker exports beyond the fmi2 functions (it ignores the exported-symbols
# list): Rust-mangled names (v0 `_R…`, legacy `_ZN…`, each with Mach-O's `_` prefix) and
# these runtime symbols (compiler-rt's OS-version checks, Rust's unwinding personality,
# the linker's image-header symbols).
DARWIN_RUNTIME_EXPORTS = {"___isPlatformVersionAtLeast", "___isOSVersionAtLeast", "_rust_eh_personality",
                          "__mh_dylib_header", "___dso_handle"}
CPU_X86_64, CPU_ARM64 = 0x01000007, 0x0100000C


#: FMI 3.0 platform tuples (FMI 3.0 §2.5.1.4) of each platform: each macOS folder
#: holds the thin slice of the universal darwin64 dylib for its architecture.
FMI3_FOLDERS = {"linux64": ["x86_64-linux"], "win64": ["x86_64-windows"],
                "darwin64": ["x86_64-darwin", "aarch64-darwin"]}


@functools.cache
def _fmus() -> list[tuple[str, bytes, str]]:
    """(label, archive bytes, edition) of every FMU file (FMI 2.0 and 3.0) and
    of every FMU inside the SSP (FMI 2.0)."""
    found = []
    for name in EVERY_FMU:
        for edition, path in (("2.0", FMU_DIR / f"{name}.fmu"), ("3.0", FMU_DIR / "fmi3" / f"{name}.fmu")):
            if not path.is_file():
                pytest.fail(f"{path} does not exist: {RELEASE_HINT}", pytrace=False)
            found.append((str(path.relative_to(FMU_DIR)), path.read_bytes(), edition))
    for name in FMI3_ONLY:
        path = FMU_DIR / "fmi3" / f"{name}.fmu"
        if not path.is_file():
            pytest.fail(f"{path} does not exist: {RELEASE_HINT}", pytrace=False)
        found.append((str(path.relative_to(FMU_DIR)), path.read_bytes(), "3.0"))
    if not SSP.is_file():
        pytest.fail(f"{SSP} does not exist: {RELEASE_HINT}", pytrace=False)
    with zipfile.ZipFile(SSP) as ssp:
        for entry in ssp.namelist():
            if entry.endswith(".fmu"):
                found.append((f"HelicopterSystem.ssp!{entry}", ssp.read(entry), "2.0"))
    return found


def _folders(platform: str, edition: str) -> list[str]:
    return [platform] if edition == "2.0" else FMI3_FOLDERS[platform]


def _binaries(platform: str, with_folder: bool = False) -> list:
    """(label, library bytes) of every library of ``platform`` in every FMU;
    ``with_folder``: (label, folder, model identifier, bytes)."""
    out = []
    for label, data, edition in _fmus():
        with zipfile.ZipFile(io.BytesIO(data)) as fmu:
            model_identifier = re.search(rb'modelIdentifier="([^"]+)"', fmu.read("modelDescription.xml")).group(1)
            for folder in _folders(platform, edition):
                entry = f"binaries/{folder}/{model_identifier.decode()}.{SUFFIX[platform]}"
                assert entry in fmu.namelist(), f"{label} has no {entry} ({RELEASE_HINT})"
                if with_folder:
                    out.append((f"{label}!{entry}", folder, model_identifier.decode(), fmu.read(entry)))
                else:
                    out.append((f"{label}!{entry}", fmu.read(entry)))
    return out


def test_every_fmu_carries_exactly_the_expected_platforms():
    # 4 FMU files per edition, HelicopterControllerSE (FMI 3.0 only) + the 3 FMUs of the system
    assert len(_fmus()) == 2 * len(EVERY_FMU) + len(FMI3_ONLY) + 3
    for label, data, edition in _fmus():
        with zipfile.ZipFile(io.BytesIO(data)) as fmu:
            folders = sorted({n.split("/")[1] for n in fmu.namelist() if n.startswith("binaries/")})
        expected = sorted(f for p in PLATFORMS for f in _folders(p, edition))
        assert folders == expected, f"{label}: binaries/ holds {folders}, expected {expected}"


# --------------------------------------------------------------------- linux64


def _version_tuple(text: str) -> tuple[int, ...]:
    return tuple(int(p) for p in text.split("."))


@pytest.mark.skipif("linux64" not in PLATFORMS, reason="HELI_PLATFORMS excludes linux64")
def test_linux64_is_manylinux2014():
    from elftools.elf.dynamic import DynamicSection
    from elftools.elf.elffile import ELFFile
    from elftools.elf.gnuversions import GNUVerNeedSection

    for label, data in _binaries("linux64"):
        elf = ELFFile(io.BytesIO(data))
        assert elf.elfclass == 64 and elf["e_machine"] == "EM_X86_64", label
        dynamic = next(s for s in elf.iter_sections() if isinstance(s, DynamicSection))
        needed = {t.needed for t in dynamic.iter_tags() if t.entry.d_tag == "DT_NEEDED"}
        assert needed, f"{label}: no DT_NEEDED at all (not a dynamically linked library?)"
        assert needed <= MANYLINUX2014_LIBS, f"{label} needs {sorted(needed - MANYLINUX2014_LIBS)}"

        versions = []
        for section in elf.iter_sections():
            if isinstance(section, GNUVerNeedSection):
                for verneed, auxiliaries in section.iter_versions():
                    versions += [(verneed.name, aux.name) for aux in auxiliaries]
        assert any(v.startswith("GLIBC_") for _, v in versions), f"{label}: no GLIBC version needs read"
        too_new = []
        for library, version in versions:
            family, _, number = version.partition("_")
            if family not in MANYLINUX2014_MAX or not re.fullmatch(r"[0-9.]+", number):
                too_new.append(f"{library}:{version} (not allowed by manylinux2014)")
            elif _version_tuple(number) > MANYLINUX2014_MAX[family]:
                too_new.append(f"{library}:{version}")
        assert not too_new, f"{label} needs symbol versions newer than manylinux2014: {too_new}"

        dynsym = elf.get_section_by_name(".dynsym")
        exported = {s.name for s in dynsym.iter_symbols()
                    if s["st_shndx"] != "SHN_UNDEF" and s["st_info"]["bind"] in ("STB_GLOBAL", "STB_WEAK")
                    and s["st_info"]["type"] == "STT_FUNC"}
        assert exported == set(FMI_FUNCTIONS), (
            f"{label}: exports {sorted(exported - set(FMI_FUNCTIONS))} beyond, "
            f"lacks {sorted(set(FMI_FUNCTIONS) - exported)}")
        names = [s.name for s in elf.iter_sections()]
        assert ".symtab" not in names and not any(n.startswith(".debug") for n in names), \
            f"{label} is not stripped: {[n for n in names if n == '.symtab' or n.startswith('.debug')]}"


# ----------------------------------------------------------------------- win64


@pytest.mark.skipif("win64" not in PLATFORMS, reason="HELI_PLATFORMS excludes win64")
def test_win64_dll_exports_only_fmi_functions_and_imports_only_system_dlls():
    import pefile

    for label, data in _binaries("win64"):
        pe = pefile.PE(data=data)
        assert pe.FILE_HEADER.Machine == pefile.MACHINE_TYPE["IMAGE_FILE_MACHINE_AMD64"], label
        assert pe.FILE_HEADER.Characteristics & pefile.IMAGE_CHARACTERISTICS["IMAGE_FILE_DLL"], f"{label}: not a DLL"
        exports = [e.name.decode() for e in pe.DIRECTORY_ENTRY_EXPORT.symbols if e.name]
        assert len(exports) == len(pe.DIRECTORY_ENTRY_EXPORT.symbols), f"{label}: exports by ordinal only"
        # Undecorated: the plain C names (no leading underscore, no @N suffix), and nothing else.
        assert sorted(exports) == sorted(FMI_FUNCTIONS), (
            f"{label}: exports {sorted(set(exports) - set(FMI_FUNCTIONS))[:20]} beyond, "
            f"lacks {sorted(set(FMI_FUNCTIONS) - set(exports))}")
        imports = {entry.dll.decode().lower() for entry in pe.DIRECTORY_ENTRY_IMPORT}
        delayed = {entry.dll.decode().lower() for entry in getattr(pe, "DIRECTORY_ENTRY_DELAY_IMPORT", [])}
        assert "kernel32.dll" in imports, f"{label}: imports {sorted(imports)}"
        foreign = sorted((imports | delayed) - WINDOWS_SYSTEM_DLLS)
        assert not foreign, f"{label} imports DLLs that are not part of Windows: {foreign}"


# -------------------------------------------------------------------- darwin64


def _macho_slice(label: str, data: bytes) -> tuple[set[str], set[str]]:
    """(linked dylibs, exported symbols) of one 64-bit little-endian Mach-O dylib."""
    magic, _cpu, _sub, filetype, ncmds, _size, _flags, _reserved = struct.unpack_from("<IiiIIIII", data, 0)
    assert magic == 0xFEEDFACF, f"{label}: not a 64-bit Mach-O (magic {magic:#x})"
    assert filetype == 6, f"{label}: file type {filetype}, not MH_DYLIB (6)"
    offset, dylibs, exported = 32, set(), set()
    LC_SYMTAB, LC_LOAD_DYLIB, LC_LOAD_WEAK_DYLIB, LC_REEXPORT_DYLIB, LC_LAZY_LOAD_DYLIB, LC_LOAD_UPWARD_DYLIB = (
        0x2, 0xC, 0x80000018, 0x8000001F, 0x20, 0x80000023)
    for _ in range(ncmds):
        cmd, cmdsize = struct.unpack_from("<II", data, offset)
        if cmd in (LC_LOAD_DYLIB, LC_LOAD_WEAK_DYLIB, LC_REEXPORT_DYLIB, LC_LAZY_LOAD_DYLIB, LC_LOAD_UPWARD_DYLIB):
            (name_offset,) = struct.unpack_from("<I", data, offset + 8)
            name = data[offset + name_offset:offset + cmdsize].split(b"\0")[0].decode()
            dylibs.add(name)
        elif cmd == LC_SYMTAB:
            symoff, nsyms, stroff, _strsize = struct.unpack_from("<IIII", data, offset + 8)
            for i in range(nsyms):
                strx, ntype, _sect, _desc, _value = struct.unpack_from("<IBBHQ", data, symoff + 16 * i)
                # N_EXT set, defined in a section (N_SECT), not a debugging entry (N_STAB)
                if ntype & 0x01 and ntype & 0x0E == 0x0E and not ntype & 0xE0:
                    exported.add(data[stroff + strx:].split(b"\0")[0].decode())
        offset += cmdsize
    return dylibs, exported


def _check_slice(label: str, arch: str, data: bytes) -> None:
    want = {"_" + f for f in FMI_FUNCTIONS}
    dylibs, exported = _macho_slice(f"{label} [{arch}]", data)
    assert "/usr/lib/libSystem.B.dylib" in dylibs, f"{label} [{arch}] links {sorted(dylibs)}"
    assert dylibs <= DARWIN_DYLIBS, f"{label} [{arch}] links {sorted(dylibs - DARWIN_DYLIBS)} beyond libSystem"
    assert want <= exported, f"{label} [{arch}]: lacks {sorted(want - exported)}"
    unexpected = sorted(name for name in exported - want - DARWIN_RUNTIME_EXPORTS
                        if not name.startswith(("__R", "__ZN")))
    assert not unexpected, f"{label} [{arch}] exports non-Rust symbols that are not fmi2/fmi3 functions: {unexpected[:20]}"


def _fat_slices(label: str, data: bytes) -> dict[int, bytes]:
    """CPU type -> slice of a universal Mach-O, which must hold x86_64 and arm64."""
    magic, count = struct.unpack_from(">II", data, 0)
    assert magic == 0xCAFEBABE, f"{label}: not a universal (fat) Mach-O (magic {magic:#x})"
    arches = [struct.unpack_from(">iiIII", data, 8 + 20 * i) for i in range(count)]
    assert sorted(a[0] for a in arches) == sorted([CPU_X86_64, CPU_ARM64]), \
        f"{label}: CPU types {[hex(a[0]) for a in arches]}, expected x86_64 and arm64"
    return {cpu: data[offset:offset + size] for cpu, _sub, offset, size, _align in arches}


@pytest.mark.skipif("darwin64" not in PLATFORMS, reason="HELI_PLATFORMS excludes darwin64")
def test_darwin64_is_universal_and_links_only_libsystem():
    """FMI 2.0 darwin64: the universal dylib, both slices checked."""
    for label, folder, _, data in _binaries("darwin64", with_folder=True):
        if folder != "darwin64":
            continue
        for cpu, data in _fat_slices(label, data).items():
            _check_slice(label, "x86_64" if cpu == CPU_X86_64 else "arm64", data)


@pytest.mark.skipif("darwin64" not in PLATFORMS, reason="HELI_PLATFORMS excludes darwin64")
def test_fmi3_macos_folders_hold_the_thin_slice_of_their_architecture():
    """FMI 3.0 §2.5.1.4: x86_64-darwin holds an x86_64 Mach-O, aarch64-darwin an arm64
    one, each thin (not the universal file twice) and, for the FMUs of both editions,
    byte for byte the slice of that architecture in the FMI 2.0 FMU's universal dylib."""
    universal = {}
    for label, folder, model_identifier, data in _binaries("darwin64", with_folder=True):
        if folder == "darwin64" and label.startswith(f"{model_identifier}.fmu"):
            universal[model_identifier] = _fat_slices(label, data)
    thin = [b for b in _binaries("darwin64", with_folder=True) if b[1] != "darwin64"]
    # Two thin slices per FMI 3.0 FMU: the four of both editions and HelicopterControllerSE.
    assert len(thin) == 2 * (len(EVERY_FMU) + len(FMI3_ONLY)), f"{len(thin)} FMI 3.0 macOS libraries"
    for label, folder, model_identifier, data in thin:
        cpu = {"x86_64-darwin": CPU_X86_64, "aarch64-darwin": CPU_ARM64}[folder]
        magic, cputype = struct.unpack_from("<Ii", data, 0)
        assert magic == 0xFEEDFACF, f"{label}: not a thin 64-bit Mach-O (magic {magic:#x})"
        assert cputype == cpu, f"{label}: CPU type {cputype:#x} in {folder}"
        if model_identifier in FMI3_ONLY:
            # No FMI 2.0 edition to compare with: the slice is checked on its own below.
            assert model_identifier not in universal
        else:
            assert data == universal[model_identifier][cpu], f"{label}: not the {folder} slice of the universal dylib"
        _check_slice(label, folder, data)
