//! The messages of the compile-time checks `mechanism!` writes.

/// A compile-time error message with numbers in it, for the checks
/// `mechanism!` writes as constants (`const _: () = …`), whose `panic!`
/// the compiler reports at the declaration: `Message::new().text("…")
/// .number(n)…` then `as_str()`. Text past its 512 bytes is dropped.
#[derive(Clone, Copy, Debug)]
pub struct Message {
    bytes: [u8; 512],
    len: usize,
}

impl Message {
    /// The empty message.
    pub const fn new() -> Self {
        Message {
            bytes: [0; 512],
            len: 0,
        }
    }

    /// The message with `s` appended.
    pub const fn text(mut self, s: &str) -> Self {
        let s = s.as_bytes();
        let mut i = 0;
        while i < s.len() && self.len < self.bytes.len() {
            self.bytes[self.len] = s[i];
            self.len += 1;
            i += 1;
        }
        self
    }

    /// The message with `n` appended in decimal.
    pub const fn number(mut self, mut n: usize) -> Self {
        let mut digits = [0u8; 20];
        let mut k = 0;
        loop {
            digits[k] = b'0' + (n % 10) as u8;
            k += 1;
            n /= 10;
            if n == 0 {
                break;
            }
        }
        while k > 0 && self.len < self.bytes.len() {
            k -= 1;
            self.bytes[self.len] = digits[k];
            self.len += 1;
        }
        self
    }

    /// The message so far (cut back to the last whole character if the
    /// text ran past its bytes).
    pub const fn as_str(&self) -> &str {
        let mut len = self.len;
        loop {
            let (head, _) = self.bytes.split_at(len);
            match core::str::from_utf8(head) {
                Ok(s) => return s,
                Err(e) => len = e.valid_up_to(),
            }
        }
    }
}

impl Default for Message {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::Message;

    #[test]
    fn messages_carry_their_numbers() {
        const M: Message = Message::new()
            .text("Loose: ")
            .number(2)
            .text(" closure equations for ")
            .number(40_000)
            .text(" passive joints");
        assert_eq!(
            M.as_str(),
            "Loose: 2 closure equations for 40000 passive joints"
        );
        assert_eq!(Message::new().number(0).as_str(), "0");
        assert_eq!(
            Message::new().number(usize::MAX).as_str(),
            usize::MAX.to_string()
        );
    }

    #[test]
    fn a_long_message_is_cut_at_a_whole_character() {
        let long = "σ".repeat(300); // 600 bytes of two-byte characters
        let m = Message::new().text("x").text(&long);
        let s = m.as_str();
        assert!(s.len() <= 512 && s.starts_with("xσ"), "{} bytes", s.len());
        // One byte, then 255 whole characters in the 511 left.
        assert_eq!(s.chars().filter(|&c| c == 'σ').count(), 255);
    }
}
