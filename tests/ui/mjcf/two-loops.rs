// Loops that close on no one body.
kinematics::mechanism! {
    pub planar mechanism FiveBar from mjcf("../../../../tests/ui/mjcf/two-loops.xml") {
        task: x, y;
    }
}

fn main() {}
