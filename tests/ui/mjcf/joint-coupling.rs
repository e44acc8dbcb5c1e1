// A joint equality, which couples joints rather than closing a loop.
kinematics::mechanism! {
    pub planar mechanism FiveBar from mjcf("../../../../tests/ui/mjcf/joint-coupling.xml") {
        task: x, y;
    }
}

fn main() {}
