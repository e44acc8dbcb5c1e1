// A chain through a floating joint.
kinematics::leg! {
    pub spatial leg Arm from urdf("../../../../tests/ui/urdf/arm.urdf", base = "cart", tip = "cart_top") {
        active shoulder;
    }
}

fn main() {}
