kinematics::leg! {
    spatial leg L {
        revolute q1 about x;
        revolute q2 about y;
        revolute q3 about z;
        revolute q4 about x;
        revolute q5 about y;
        revolute q6 about z;
        revolute q7 about x;
        revolute q8 about y;
        revolute q9 about z;
        revolute q10 about x;
        revolute q11 about y;
        revolute q12 about z;
        revolute q13 about x;
    }
}

fn main() {}
