kinematics::leg! {
    planar leg L {
        revolute q1 about z;
        translate(1.0f32, 0.0);
    }
}

fn main() {}
