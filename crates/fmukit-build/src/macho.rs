//! The thin macOS slices of a Mach-O library, for FMI 3.0's two macOS folders
//! (§2.5.1.4: `x86_64-darwin`, `aarch64-darwin`): a universal ("fat") dylib
//! is cut as `lipo -thin` would (the bytes at each slice's offset and size);
//! a thin dylib serves its own architecture's folder only.

/// A universal file's header (big-endian), a 64-bit thin file's
/// (little-endian on x86_64 and arm64), and the CPU types of the two macOS
/// architectures (`<mach/machine.h>`).
const FAT_MAGIC: u32 = 0xCAFE_BABE;
const MH_MAGIC_64: u32 = 0xFEED_FACF;
const CPU_TYPE_X86_64: u32 = 0x0100_0007;
const CPU_TYPE_ARM64: u32 = 0x0100_000C;

/// The FMI 3.0 folder of a Mach-O CPU type.
fn folder_of(cpu_type: u32) -> Option<&'static str> {
    match cpu_type {
        CPU_TYPE_X86_64 => Some("x86_64-darwin"),
        CPU_TYPE_ARM64 => Some("aarch64-darwin"),
        _ => None,
    }
}

fn be32(bytes: &[u8], at: usize) -> Option<u32> {
    Some(u32::from_be_bytes(bytes.get(at..at + 4)?.try_into().ok()?))
}

fn le32(bytes: &[u8], at: usize) -> Option<u32> {
    Some(u32::from_le_bytes(bytes.get(at..at + 4)?.try_into().ok()?))
}

/// The CPU type of a thin 64-bit Mach-O file.
fn thin_cpu_type(bytes: &[u8]) -> Option<u32> {
    (le32(bytes, 0)? == MH_MAGIC_64).then(|| le32(bytes, 4)).flatten()
}

/// The thin libraries in a macOS library, with the FMI 3.0 folder of each:
/// every x86_64 and arm64 slice of a universal file, or a thin file itself.
/// Refused: anything else, a slice outside the file, or one whose own header
/// names another CPU type.
pub fn darwin_slices(bytes: &[u8]) -> Result<Vec<(&'static str, &[u8])>, String> {
    if let Some(cpu) = thin_cpu_type(bytes) {
        let folder =
            folder_of(cpu).ok_or_else(|| format!("a thin Mach-O of CPU type {cpu:#x}, not x86_64 or arm64"))?;
        return Ok(vec![(folder, bytes)]);
    }
    if be32(bytes, 0) != Some(FAT_MAGIC) {
        return Err("not a Mach-O library (neither universal nor 64-bit thin)".into());
    }
    let count = be32(bytes, 4).ok_or("a universal Mach-O header cut short")? as usize;
    let mut slices = Vec::new();
    for k in 0..count {
        let at = 8 + 20 * k;
        let field = |n: usize| be32(bytes, at + 4 * n).ok_or_else(|| format!("fat_arch {k} cut short"));
        let (cpu, offset, size) = (field(0)?, field(2)? as usize, field(3)? as usize);
        let Some(folder) = folder_of(cpu) else { continue };
        let slice = offset
            .checked_add(size)
            .and_then(|end| bytes.get(offset..end))
            .ok_or_else(|| format!("the slice of CPU type {cpu:#x} lies outside the file"))?;
        if thin_cpu_type(slice) != Some(cpu) {
            return Err(format!("the slice of CPU type {cpu:#x} is not a 64-bit Mach-O of that CPU type"));
        }
        slices.push((folder, slice));
    }
    if slices.is_empty() {
        return Err("a universal Mach-O without an x86_64 or arm64 slice".into());
    }
    Ok(slices)
}

/// The library for the FMI 3.0 macOS `folder` in `bytes`: its thin slice, or
/// `None` when the library has no slice of that architecture (a thin library
/// built for the other one).
pub fn slice_for(folder: &str, bytes: &[u8]) -> Result<Option<Vec<u8>>, String> {
    Ok(darwin_slices(bytes)?.into_iter().find(|(f, _)| *f == folder).map(|(_, slice)| slice.to_vec()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A thin 64-bit Mach-O header of `cpu`, padded with `fill`.
    fn thin(cpu: u32, fill: u8, len: usize) -> Vec<u8> {
        let mut bytes = Vec::new();
        bytes.extend_from_slice(&MH_MAGIC_64.to_le_bytes());
        bytes.extend_from_slice(&cpu.to_le_bytes());
        bytes.resize(len, fill);
        bytes
    }

    /// A universal file of `slices` (cpu, bytes), laid out as lipo does:
    /// header, fat_arch records, then each slice at a 16-byte aligned offset.
    fn universal(slices: &[(u32, Vec<u8>)]) -> Vec<u8> {
        let mut out = Vec::new();
        out.extend_from_slice(&FAT_MAGIC.to_be_bytes());
        out.extend_from_slice(&(slices.len() as u32).to_be_bytes());
        let mut offset = 8 + 20 * slices.len();
        let mut body = Vec::new();
        for (cpu, bytes) in slices {
            offset = offset.next_multiple_of(16);
            for v in [*cpu, 0, offset as u32, bytes.len() as u32, 4] {
                out.extend_from_slice(&v.to_be_bytes());
            }
            body.push((offset, bytes));
            offset += bytes.len();
        }
        for (at, bytes) in body {
            out.resize(at, 0);
            out.extend_from_slice(bytes);
        }
        out
    }

    #[test]
    fn a_universal_library_is_cut_into_its_two_slices() {
        let (x86, arm) = (thin(CPU_TYPE_X86_64, 0x11, 40), thin(CPU_TYPE_ARM64, 0x22, 56));
        let fat = universal(&[(CPU_TYPE_X86_64, x86.clone()), (CPU_TYPE_ARM64, arm.clone())]);
        assert_eq!(darwin_slices(&fat).unwrap(), vec![("x86_64-darwin", &x86[..]), ("aarch64-darwin", &arm[..])]);
        assert_eq!(slice_for("aarch64-darwin", &fat).unwrap(), Some(arm));
    }

    #[test]
    fn a_thin_library_fills_its_own_folder_only() {
        let arm = thin(CPU_TYPE_ARM64, 0x22, 32);
        assert_eq!(slice_for("aarch64-darwin", &arm).unwrap(), Some(arm.clone()));
        assert_eq!(slice_for("x86_64-darwin", &arm).unwrap(), None);
    }

    #[test]
    fn what_is_no_mach_o_or_lies_is_refused() {
        assert!(darwin_slices(b"\x7fELF....").unwrap_err().contains("not a Mach-O"));
        let mut fat = universal(&[(CPU_TYPE_X86_64, thin(CPU_TYPE_X86_64, 1, 40))]);
        fat.truncate(fat.len() - 1);
        assert!(darwin_slices(&fat).unwrap_err().contains("outside the file"));
        // A slice whose own header names the other CPU type.
        let fat = universal(&[(CPU_TYPE_X86_64, thin(CPU_TYPE_ARM64, 1, 40))]);
        assert!(darwin_slices(&fat).unwrap_err().contains("not a 64-bit Mach-O of that CPU type"));
        assert!(darwin_slices(&thin(7, 0, 16)).unwrap_err().contains("not x86_64 or arm64"));
        let none = universal(&[(7, thin(7, 0, 16))]);
        assert!(darwin_slices(&none).unwrap_err().contains("without an x86_64 or arm64 slice"));
    }
}
