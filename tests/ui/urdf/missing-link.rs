// A tip link the file does not have.
kinematics::leg! {
    pub spatial leg Arm from urdf("../../../../tests/ui/urdf/arm.urdf", base = "base_link", tip = "tool9") {
        active shoulder;
    }
}

fn main() {}
