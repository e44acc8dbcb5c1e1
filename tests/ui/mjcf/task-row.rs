// A task row the loop does not close on: one connect closes on a point.
kinematics::mechanism! {
    pub planar mechanism FiveBar from mjcf("../../../../tests/ui/mjcf/five-bar.xml") {
        task: x, y, phi;
    }
}

fn main() {}
