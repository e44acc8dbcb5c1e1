//! The board's program: runs the workload and prints each result's values
//! as the bits of each `f32` in hexadecimal, one result a line
//! (`name: bits bits …`), then exits QEMU through semihosting.
//!
//! Each measured region prints `region: name` as it begins and
//! `stack: name bytes` when it ends: the depth of stack it used, from the
//! stack painted before it. Its instructions are counted outside, by the
//! `measure/regions.c` QEMU plugin, between two runs of [`kinematics_mark`].
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use cortex_m_semihosting::debug::{self, EXIT_FAILURE, EXIT_SUCCESS};
use cortex_m_semihosting::{hprint, hprintln};
use firmware::Report;

/// Prints each result.
struct Semihosting {
    failed: bool,
}

/// Where the plugin counts from: run as each measured region begins and
/// ends, nothing else.
#[unsafe(no_mangle)]
#[inline(never)]
pub extern "C" fn kinematics_mark() {
    core::sync::atomic::compiler_fence(core::sync::atomic::Ordering::SeqCst);
}

/// The word the free stack is painted with.
const PAINT: u32 = 0xC0FF_EE11;

unsafe extern "C" {
    /// The lowest address the stack may reach (cortex-m-rt's, past the
    /// statics), and its top.
    static mut _stack_end: u32;
    static _stack_start: u32;
}

/// The stack below the caller's frame (less a margin for the calls that
/// paint it), painted.
#[inline(never)]
fn paint_stack() {
    let here = 0u32;
    let top_of_free = core::ptr::addr_of!(here) as usize - 256;
    let mut p = core::ptr::addr_of_mut!(_stack_end) as usize;
    while p < top_of_free {
        // SAFETY: between the end of the statics and below this frame, the
        // stack's unused part, which nothing else reads or writes.
        unsafe { core::ptr::write_volatile(p as *mut u32, PAINT) };
        p += 4;
    }
}

/// How deep the stack has reached since it was painted, in bytes.
#[inline(never)]
fn stack_used() -> usize {
    let top = core::ptr::addr_of!(_stack_start) as usize;
    let mut p = core::ptr::addr_of_mut!(_stack_end) as usize;
    // SAFETY: the same unused part of the stack, read.
    while p < top && unsafe { core::ptr::read_volatile(p as *const u32) } == PAINT {
        p += 4;
    }
    top - p
}

impl Report for Semihosting {
    fn values(&mut self, name: &str, values: &[f32]) {
        hprint!("{}:", name);
        for v in values {
            hprint!(" {:08x}", v.to_bits());
        }
        hprintln!();
    }

    fn failed(&mut self, name: &str) {
        hprintln!("{}: failed", name);
        self.failed = true;
    }

    fn begin(&mut self, name: &str) {
        hprintln!("region: {}", name);
        paint_stack();
        kinematics_mark();
    }

    fn end(&mut self) {
        kinematics_mark();
        hprintln!("stack: {}", stack_used());
    }
}

#[entry]
fn main() -> ! {
    let mut out = Semihosting { failed: false };
    firmware::run(&mut out);
    debug::exit(if out.failed {
        EXIT_FAILURE
    } else {
        EXIT_SUCCESS
    });
    // (On a board without a debugger attached, nothing exits: wait.)
    loop {
        cortex_m::asm::wfi();
    }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    // (No message: its formatting would be most of the flash.)
    hprintln!("panicked");
    debug::exit(EXIT_FAILURE);
    loop {
        cortex_m::asm::wfi();
    }
}
