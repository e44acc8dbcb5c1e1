//! The board's program: runs the workload and prints each result's values
//! as the bits of each `f32` in hexadecimal, one result a line
//! (`name: bits bits …`), then exits QEMU through semihosting.
#![no_std]
#![no_main]

use core::fmt::Debug;

use cortex_m_rt::entry;
use cortex_m_semihosting::debug::{self, EXIT_FAILURE, EXIT_SUCCESS};
use cortex_m_semihosting::{hprint, hprintln};
use firmware::Report;

/// Prints each result.
struct Semihosting {
    failed: bool,
}

impl Report for Semihosting {
    fn values(&mut self, name: &str, values: &[f32]) {
        hprint!("{}:", name);
        for v in values {
            hprint!(" {:08x}", v.to_bits());
        }
        hprintln!();
    }

    fn failed(&mut self, name: &str, why: &dyn Debug) {
        hprintln!("{}: failed: {:?}", name, why);
        self.failed = true;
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
fn panic(info: &core::panic::PanicInfo) -> ! {
    hprintln!("panicked: {}", info);
    debug::exit(EXIT_FAILURE);
    loop {
        cortex_m::asm::wfi();
    }
}
