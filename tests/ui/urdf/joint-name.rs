// A joint whose name is no Rust identifier.
kinematics::leg! {
    pub spatial leg Arm from urdf("../../../../tests/ui/urdf/arm.urdf", base = "island", tip = "islet") {
        active shoulder;
    }
}

fn main() {}
