//! Vehicle physics of an underwater vehicle (Fossen form), generic over the scalar type.
