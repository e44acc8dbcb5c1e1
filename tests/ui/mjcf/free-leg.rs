// A free joint on a leg.
kinematics::mechanism! {
    pub planar mechanism FiveBar from mjcf("../../../../tests/ui/mjcf/free-leg.xml") {
        task: x, y;
    }
}

fn main() {}
