// A file whose arms no constraint joins.
kinematics::mechanism! {
    pub planar mechanism FiveBar from mjcf("../../../../tests/ui/mjcf/no-loop.xml") {
        task: x, y;
    }
}

fn main() {}
